//! # linksyn-report
//!
//! What people look at: SVG drawings of atlases, topologies and mechanisms; the results
//! report (HTML with an animation), PNG renderings and DXF exports of sized mechanisms.
//!
//! Pipeline position: atlas → number synthesis → decomposition → sizing → motion → **report**.

pub mod atlas_sheet;
pub mod build_table;
pub mod csv_export;
pub mod dxf;
pub mod function_plot;
pub mod html;
pub mod layout;
pub mod limits_html;
pub mod limits_map;
pub mod mechanism;
pub mod motion_svg;
pub mod occurrence_sketch;
pub mod png;
pub mod sketch;
mod slider;
pub mod svg;
pub mod topology_graph;

pub use csv_export::{ranking_csv, solution_csv};
pub use dxf::{solution_dxf, solution_dxf_all_positions};
pub use function_plot::function_error_svg;
pub use html::{report_html, write_report};
pub use mechanism::{mechanism_svg, solution_positions_svg, trajectories_svg};
pub use motion_svg::motion_svg;
pub use png::svg_to_png;
