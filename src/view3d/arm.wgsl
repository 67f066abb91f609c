// Shaded cylinders (instanced) and grid lines for the 3D arm view.

struct Globals {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    // x: 1 when the target is not sRGB (encode gamma here), y: ambient
    params: vec4<f32>,
};

@group(0) @binding(0) var<uniform> g: Globals;

struct MeshIn {
    @location(0) pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) m0: vec4<f32>,
    @location(3) m1: vec4<f32>,
    @location(4) m2: vec4<f32>,
    @location(5) m3: vec4<f32>,
    @location(6) n0: vec4<f32>,
    @location(7) n1: vec4<f32>,
    @location(8) n2: vec4<f32>,
    @location(9) color: vec4<f32>,
};

struct MeshOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_mesh(v: MeshIn) -> MeshOut {
    let model = mat4x4<f32>(v.m0, v.m1, v.m2, v.m3);
    let nmat = mat3x3<f32>(v.n0.xyz, v.n1.xyz, v.n2.xyz);
    let world = model * vec4<f32>(v.pos, 1.0);
    var out: MeshOut;
    out.clip = g.view_proj * world;
    out.world = world.xyz;
    out.normal = normalize(nmat * v.normal);
    out.color = v.color;
    return out;
}

struct CellIn {
    @location(0) pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    // xyz: centre, w: edge length
    @location(2) centre_size: vec4<f32>,
    @location(3) color: vec4<f32>,
};

// A box of the volume view: the unit cube scaled about its centre.
@vertex
fn vs_cell(v: CellIn) -> MeshOut {
    let world = v.centre_size.xyz + v.pos * v.centre_size.w;
    var out: MeshOut;
    out.clip = g.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    out.normal = v.normal;
    out.color = v.color;
    return out;
}

fn encode(c: vec3<f32>) -> vec3<f32> {
    if (g.params.x > 0.5) {
        return pow(clamp(c, vec3<f32>(0.0), vec3<f32>(1.0)), vec3<f32>(1.0 / 2.2));
    }
    return c;
}

@fragment
fn fs_mesh(i: MeshOut) -> @location(0) vec4<f32> {
    let n = normalize(i.normal);
    let v = normalize(g.eye.xyz - i.world);
    let key = normalize(vec3<f32>(0.4, -0.5, 0.8));
    let fill = normalize(vec3<f32>(-0.6, 0.4, 0.3));
    let diffuse = max(dot(n, key), 0.0) * 0.75 + max(dot(n, fill), 0.0) * 0.25;
    let h = normalize(key + v);
    let spec = pow(max(dot(n, h), 0.0), 40.0) * 0.35;
    let base = pow(i.color.rgb, vec3<f32>(2.2));
    let lit = base * (g.params.y + diffuse) + vec3<f32>(spec);
    return vec4<f32>(encode(lit), i.color.a);
}

struct LineIn {
    @location(0) pos: vec3<f32>,
    @location(1) color: vec4<f32>,
};

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_line(v: LineIn) -> LineOut {
    var out: LineOut;
    out.clip = g.view_proj * vec4<f32>(v.pos, 1.0);
    out.color = v.color;
    return out;
}

@fragment
fn fs_line(i: LineOut) -> @location(0) vec4<f32> {
    let c = pow(i.color.rgb, vec3<f32>(2.2));
    return vec4<f32>(encode(c), i.color.a);
}
