//! The look shared by the panels and the 3D view: the colours and names from files as the font can draw them.

pub mod palette;
pub mod shown_text;
