pub struct Section; pub fn section(_m:&crate::grid::Mesh,_l:f64)->Option<Section>{None}
