//! SVG to PNG with resvg, using only the bundled font.
//!
//! The font is DejaVu Sans (`assets/DejaVuSans.ttf`, Bitstream Vera licence with the DejaVu
//! changes in the public domain, see `assets/DejaVuSans-LICENSE.txt`), compiled into the
//! binary with `include_bytes!`. No system font is ever loaded and every generic family
//! (`sans-serif`, `serif`, …) resolves to it, so a render is byte-identical on every machine.

use std::fmt;
use std::sync::{Arc, OnceLock};

use resvg::{tiny_skia, usvg};

/// The bundled font file.
pub const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
/// Its family name.
pub const FONT_FAMILY: &str = "DejaVu Sans";

/// Why an SVG could not be rendered.
#[derive(Debug)]
pub enum PngError {
    /// The SVG did not parse.
    Svg(String),
    /// The requested width is zero, or the picture has no area.
    Size,
    /// The PNG encoder failed.
    Encode(String),
}

impl fmt::Display for PngError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PngError::Svg(e) => write!(f, "the SVG does not parse: {e}"),
            PngError::Size => write!(f, "the picture has no area"),
            PngError::Encode(e) => write!(f, "PNG encoding failed: {e}"),
        }
    }
}

impl std::error::Error for PngError {}

/// The font database: the bundled font only, set as every generic family.
fn fontdb() -> Arc<usvg::fontdb::Database> {
    static DB: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_font_data(FONT.to_vec());
        db.set_sans_serif_family(FONT_FAMILY);
        db.set_serif_family(FONT_FAMILY);
        db.set_monospace_family(FONT_FAMILY);
        db.set_cursive_family(FONT_FAMILY);
        db.set_fantasy_family(FONT_FAMILY);
        Arc::new(db)
    })
    .clone()
}

/// Renders `svg` to a PNG `width` pixels wide (the height follows the aspect ratio), on
/// the bundled font only.
pub fn svg_to_png(svg: &str, width: u32) -> Result<Vec<u8>, PngError> {
    if width == 0 {
        return Err(PngError::Size);
    }
    let options = usvg::Options {
        font_family: FONT_FAMILY.to_string(),
        fontdb: fontdb(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| PngError::Svg(e.to_string()))?;
    let size = tree.size();
    let scale = width as f32 / size.width();
    let height = (size.height() * scale).round().max(1.0) as u32;
    let mut pixmap = tiny_skia::Pixmap::new(width, height).ok_or(PngError::Size)?;
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| PngError::Encode(e.to_string()))
}
