//! The 3D view: the orbit camera, the meshes, the wgpu renderer and its shaders, the ellipsoids, the workspace volume, a picture of the view.

pub mod arm_mesh;
pub mod arm_renderer;
pub mod arm_view;
pub mod camera;
pub mod ellipsoids;
pub mod view_picture;
pub mod volume_view;
