//! GPU side of the 3D view: wgpu pipelines for instanced, lit cylinders, for grid lines, for
//! the volume view's translucent boxes (instanced cubes, far to near, depth-tested without
//! depth writes, re-uploaded only when they change) and for translucent ellipsoids (instanced
//! spheres, depth-tested without depth writes, drawn after the opaque arm: back faces, then
//! front faces), drawn inside egui's render pass through an egui-wgpu paint callback with a
//! depth buffer.

use bytemuck::{Pod, Zeroable};
use egui_wgpu::wgpu;
use egui_wgpu::wgpu::util::DeviceExt as _;

use crate::view3d::arm_mesh::{
    CellInstance, Instance, LineVertex, MeshVertex, unit_cube, unit_cylinder, unit_sphere,
};
use crate::view3d::volume_view::CellBatch;

/// Depth bits requested from eframe (`NativeOptions::depth_buffer`, `WebOptions::depth_buffer`);
/// the pipelines below must use the same format.
pub const DEPTH_BITS: u8 = 24;

/// Uniforms of `arm.wgsl`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Globals {
    /// Clip-from-world matrix (columns).
    pub view_proj: [[f32; 4]; 4],
    /// Eye position (w unused).
    pub eye: [f32; 4],
    /// x: 1 to gamma-encode in the shader; y: ambient light.
    pub params: [f32; 4],
}

/// Pipelines and buffers, kept in egui-wgpu's callback resources.
pub struct ArmRenderer {
    mesh_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    /// Translucent ellipsoids: back faces (culling the front) and front faces.
    shell_pipelines: [wgpu::RenderPipeline; 2],
    sphere: wgpu::Buffer,
    sphere_len: u32,
    /// The volume view's boxes: pipeline, cube, instances and the key of the batch uploaded.
    cell_pipeline: wgpu::RenderPipeline,
    cube: wgpu::Buffer,
    cube_len: u32,
    cells: InstanceBuffer<CellInstance>,
    cells_key: Option<u64>,
    shells: InstanceBuffer,
    ghosts: InstanceBuffer,
    bind_group: wgpu::BindGroup,
    uniforms: wgpu::Buffer,
    mesh: wgpu::Buffer,
    mesh_len: u32,
    instances: InstanceBuffer,
    lines: wgpu::Buffer,
    line_cap: usize,
    line_len: u32,
    gamma_encode: bool,
}

fn buffer(
    device: &wgpu::Device,
    label: &str,
    size: usize,
    usage: wgpu::BufferUsages,
) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: size.max(16) as u64,
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// One frame's instances.
#[derive(Debug, Clone, Copy)]
pub struct Geometry<'a> {
    /// Opaque cylinders (the arm).
    pub cylinders: &'a [Instance],
    /// Translucent cylinders (ghost arms), drawn after the opaque ones.
    pub ghosts: &'a [Instance],
    /// Translucent ellipsoids, drawn last, innermost first.
    pub shells: &'a [Instance],
    /// The volume view's boxes, drawn after the opaque arm, before the ghosts.
    pub cells: Option<&'a CellBatch>,
}

/// A growable vertex buffer of instances ([`Instance`]s unless said otherwise).
struct InstanceBuffer<T = Instance> {
    label: &'static str,
    buffer: wgpu::Buffer,
    cap: usize,
    len: u32,
    kind: std::marker::PhantomData<T>,
}

impl<T: Pod> InstanceBuffer<T> {
    fn new(device: &wgpu::Device, label: &'static str, cap: usize) -> Self {
        Self {
            label,
            buffer: buffer(
                device,
                label,
                cap * size_of::<T>(),
                wgpu::BufferUsages::VERTEX,
            ),
            cap,
            len: 0,
            kind: std::marker::PhantomData,
        }
    }

    fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, instances: &[T]) {
        if instances.len() > self.cap {
            *self = Self::new(device, self.label, instances.len().next_power_of_two());
        }
        if !instances.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytemuck::cast_slice(instances));
        }
        self.len = instances.len() as u32;
    }
}

/// An instanced, lit mesh pipeline: the mesh's vertices (position, normal) in buffer 0, the
/// instances (`instance_attrs`, `stride` bytes each, from location 2) in buffer 1, vertex
/// entry point `vertex`, fragment `fs_mesh`; `cull` one side or none.
struct Instanced<'a> {
    label: &'a str,
    vertex: &'a str,
    instance_attrs: &'a [wgpu::VertexAttribute],
    stride: u64,
    cull: Option<wgpu::Face>,
}

fn instanced_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    shader: &wgpu::ShaderModule,
    depth: Option<wgpu::DepthStencilState>,
    targets: &[Option<wgpu::ColorTargetState>],
    p: &Instanced<'_>,
) -> wgpu::RenderPipeline {
    let mesh_attrs = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(p.label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some(p.vertex),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[
                Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<MeshVertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &mesh_attrs,
                }),
                Some(wgpu::VertexBufferLayout {
                    array_stride: p.stride,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: p.instance_attrs,
                }),
            ],
        },
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::TriangleList,
            cull_mode: p.cull,
            ..wgpu::PrimitiveState::default()
        },
        depth_stencil: depth,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some("fs_mesh"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets,
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// The pipeline of [`Instance`]d meshes (`vs_mesh`): the cylinders (no culling, depth
/// written) or the ellipsoids' shells (`cull` one side, depth tested only).
fn mesh_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    shader: &wgpu::ShaderModule,
    depth: Option<wgpu::DepthStencilState>,
    targets: &[Option<wgpu::ColorTargetState>],
    cull: Option<wgpu::Face>,
) -> wgpu::RenderPipeline {
    let inst_attrs = wgpu::vertex_attr_array![
        2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
        6 => Float32x4, 7 => Float32x4, 8 => Float32x4, 9 => Float32x4
    ];
    let p = Instanced {
        label: "arm mesh",
        vertex: "vs_mesh",
        instance_attrs: &inst_attrs,
        stride: size_of::<Instance>() as u64,
        cull,
    };
    instanced_pipeline(device, layout, shader, depth, targets, &p)
}

/// The pipeline of the volume view's boxes (`vs_cell`, [`CellInstance`]s): front faces only,
/// depth tested without depth writes (translucent, drawn far to near).
fn cell_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    shader: &wgpu::ShaderModule,
    depth: Option<wgpu::DepthStencilState>,
    targets: &[Option<wgpu::ColorTargetState>],
) -> wgpu::RenderPipeline {
    let inst_attrs = wgpu::vertex_attr_array![2 => Float32x4, 3 => Float32x4];
    let p = Instanced {
        label: "volume cells",
        vertex: "vs_cell",
        instance_attrs: &inst_attrs,
        stride: size_of::<CellInstance>() as u64,
        cull: Some(wgpu::Face::Back),
    };
    instanced_pipeline(device, layout, shader, depth, targets, &p)
}

/// The pipeline of the grid lines (`vs_line`, `fs_line`).
fn line_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    shader: &wgpu::ShaderModule,
    depth: Option<wgpu::DepthStencilState>,
    targets: &[Option<wgpu::ColorTargetState>],
) -> wgpu::RenderPipeline {
    let line_attrs = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("arm grid"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some("vs_line"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<LineVertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &line_attrs,
            })],
        },
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::LineList,
            ..wgpu::PrimitiveState::default()
        },
        depth_stencil: depth,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some("fs_line"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets,
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A vertex buffer holding `vertices`, with their count.
fn mesh_buffer(device: &wgpu::Device, label: &str, vertices: &[MeshVertex]) -> (wgpu::Buffer, u32) {
    let buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: bytemuck::cast_slice(vertices),
        usage: wgpu::BufferUsages::VERTEX,
    });
    (buffer, vertices.len() as u32)
}

/// The bind group layout of the uniforms ([`Globals`], binding 0).
fn globals_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("arm globals"),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        }],
    })
}

impl ArmRenderer {
    /// Creates the pipelines for the given colour target format.
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("arm.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("arm.wgsl").into()),
        });
        let bgl = globals_layout(device);
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("arm layout"),
            bind_group_layouts: &[Some(&bgl)],
            immediate_size: 0,
        });
        let uniforms = buffer(
            device,
            "arm globals",
            size_of::<Globals>(),
            wgpu::BufferUsages::UNIFORM,
        );
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("arm globals"),
            layout: &bgl,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        let depth = egui_wgpu::depth_format_from_bits(DEPTH_BITS, 0).map(|format| {
            wgpu::DepthStencilState {
                format,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            }
        });
        let blend = Some(wgpu::ColorTargetState {
            format: target_format,
            blend: Some(wgpu::BlendState::ALPHA_BLENDING),
            write_mask: wgpu::ColorWrites::ALL,
        });
        let targets = std::slice::from_ref(&blend);
        let arm_pipeline = mesh_pipeline(device, &layout, &shader, depth.clone(), targets, None);
        let line_pipeline = line_pipeline(device, &layout, &shader, depth.clone(), targets);
        let tested = depth.map(|d| wgpu::DepthStencilState {
            depth_write_enabled: Some(false),
            ..d
        });
        let shell_pipelines = [wgpu::Face::Front, wgpu::Face::Back].map(|face| {
            mesh_pipeline(
                device,
                &layout,
                &shader,
                tested.clone(),
                targets,
                Some(face),
            )
        });
        let cell_pipeline = cell_pipeline(device, &layout, &shader, tested.clone(), targets);
        let (cube, cube_len) = mesh_buffer(device, "unit cube", &unit_cube());
        let (sphere, sphere_len) = mesh_buffer(device, "unit sphere", &unit_sphere(24, 40));
        let (mesh, mesh_len) = mesh_buffer(device, "unit cylinder", &unit_cylinder(28));
        Self {
            mesh_pipeline: arm_pipeline,
            line_pipeline,
            shell_pipelines,
            sphere,
            sphere_len,
            cell_pipeline,
            cube,
            cube_len,
            cells: InstanceBuffer::new(device, "volume cells", 1024),
            cells_key: None,
            shells: InstanceBuffer::new(device, "ellipsoid instances", 4),
            ghosts: InstanceBuffer::new(device, "ghost instances", 64),
            bind_group,
            uniforms,
            mesh,
            mesh_len,
            instances: InstanceBuffer::new(device, "arm instances", 64),
            lines: buffer(
                device,
                "arm grid",
                256 * size_of::<LineVertex>(),
                wgpu::BufferUsages::VERTEX,
            ),
            line_cap: 256,
            line_len: 0,
            gamma_encode: !target_format.is_srgb(),
        }
    }

    /// Uploads this frame's uniforms, geometry and lines.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        globals: &Globals,
        geometry: &Geometry<'_>,
        lines: &[LineVertex],
    ) {
        let mut g = *globals;
        g.params[0] = if self.gamma_encode { 1.0 } else { 0.0 };
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&g));
        self.instances.upload(device, queue, geometry.cylinders);
        self.ghosts.upload(device, queue, geometry.ghosts);
        self.shells.upload(device, queue, geometry.shells);
        match geometry.cells {
            Some(batch) if self.cells_key != Some(batch.key) => {
                self.cells.upload(device, queue, &batch.cells);
                self.cells_key = Some(batch.key);
            }
            Some(_) => {}
            None => {
                self.cells.len = 0;
                self.cells_key = None;
            }
        }
        if lines.len() > self.line_cap {
            self.line_cap = lines.len().next_power_of_two();
            self.lines = buffer(
                device,
                "arm grid",
                self.line_cap * size_of::<LineVertex>(),
                wgpu::BufferUsages::VERTEX,
            );
        }
        if !lines.is_empty() {
            queue.write_buffer(&self.lines, 0, bytemuck::cast_slice(lines));
        }
        self.line_len = lines.len() as u32;
    }

    /// Draws into egui's render pass (viewport and scissor already set to the view).
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'static>) {
        pass.set_bind_group(0, &self.bind_group, &[]);
        if self.line_len > 0 {
            pass.set_pipeline(&self.line_pipeline);
            pass.set_vertex_buffer(0, self.lines.slice(..));
            pass.draw(0..self.line_len, 0..1);
        }
        if self.instances.len > 0 {
            pass.set_pipeline(&self.mesh_pipeline);
            pass.set_vertex_buffer(0, self.mesh.slice(..));
            pass.set_vertex_buffer(1, self.instances.buffer.slice(..));
            pass.draw(0..self.mesh_len, 0..self.instances.len);
        }
        if self.cells.len > 0 {
            pass.set_pipeline(&self.cell_pipeline);
            pass.set_vertex_buffer(0, self.cube.slice(..));
            pass.set_vertex_buffer(1, self.cells.buffer.slice(..));
            pass.draw(0..self.cube_len, 0..self.cells.len);
        }
        if self.ghosts.len > 0 {
            // Translucent cylinders: back faces, then front faces.
            pass.set_vertex_buffer(0, self.mesh.slice(..));
            pass.set_vertex_buffer(1, self.ghosts.buffer.slice(..));
            for pipeline in &self.shell_pipelines {
                pass.set_pipeline(pipeline);
                pass.draw(0..self.mesh_len, 0..self.ghosts.len);
            }
        }
        let n = self.shells.len;
        if n > 0 {
            // Back faces outermost first, then front faces innermost first: far to near for
            // nested convex shells.
            pass.set_vertex_buffer(0, self.sphere.slice(..));
            pass.set_vertex_buffer(1, self.shells.buffer.slice(..));
            pass.set_pipeline(&self.shell_pipelines[0]);
            for i in (0..n).rev() {
                pass.draw(0..self.sphere_len, i..i + 1);
            }
            pass.set_pipeline(&self.shell_pipelines[1]);
            for i in 0..n {
                pass.draw(0..self.sphere_len, i..i + 1);
            }
        }
    }
}
