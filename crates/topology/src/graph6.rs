//! graph6 exchange format (being written).
