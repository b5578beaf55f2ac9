// The GPU twin of Cloud::step: one invocation advances one particle by one step of params.dt.
// Same formulas, order of operations, guard constant and PCG hash as field.rs, integrator.rs,
// cloud.rs, emitter.rs and random.rs, so the two agree within f32 round-off (the GPU may fuse a
// multiply and an add, and its sqrt, division, pow, sin and cos are less exact).
// The uniform's layout is described (and packed) in gpu_params.rs.

const MIN_DISTANCE_SQUARED: f32 = 1e-6;
const MAX_ATTRACTORS: u32 = 4u;
// The f32 nearest 1/6 (RK4's weight), 1/3 (the ball's cube root) and 2π.
const SIXTH: f32 = 0.16666667;
const ONE_THIRD: f32 = 0.33333334;
const TAU: f32 = 6.2831855;
// 2^-24: the top 24 bits of a hash become a float in [0, 1).
const UNIT_SCALE: f32 = 5.9604645e-8;

struct Attractor {
    position: vec3<f32>,
    strength: f32,
    softening: f32,
}

struct Params {
    count: u32,
    integrator: u32,
    dt: f32,
    seed: u32,
    gravity: vec3<f32>,
    gravity_on: u32,
    spring_anchor: vec3<f32>,
    spring_stiffness: f32,
    vortex_center: vec3<f32>,
    vortex_strength: f32,
    vortex_axis: vec3<f32>,
    vortex_on: u32,
    spring_on: u32,
    drag_on: u32,
    drag: f32,
    attractor_count: u32,
    ground_on: u32,
    ground_height: f32,
    ground_restitution: f32,
    emitter_shape: u32,
    emitter_center: vec3<f32>,
    emitter_size: f32,
    emitter_direction: vec3<f32>,
    emitter_speed: f32,
    emitter_cone_cos: f32,
    emitter_lifetime: f32,
    attractors: array<Attractor, 4>,
}

struct Motion {
    position: vec3<f32>,
    velocity: vec3<f32>,
}

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var<storage, read_write> position_x: array<f32>;
@group(0) @binding(2) var<storage, read_write> position_y: array<f32>;
@group(0) @binding(3) var<storage, read_write> position_z: array<f32>;
@group(0) @binding(4) var<storage, read_write> velocity_x: array<f32>;
@group(0) @binding(5) var<storage, read_write> velocity_y: array<f32>;
@group(0) @binding(6) var<storage, read_write> velocity_z: array<f32>;
@group(0) @binding(7) var<storage, read_write> ages: array<f32>;
@group(0) @binding(8) var<storage, read_write> generations: array<u32>;

// random.rs: the PCG hash (pcg-rxs-m-xs-32), Jarzynski & Olano 2020.
fn pcg_hash(value: u32) -> u32 {
    let state = value * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

// random.rs `uniform`: the chained hash of (seed, index, generation, draw).
fn uniform_draw(index: u32, generation: u32, draw: u32) -> f32 {
    var hash = pcg_hash(params.seed);
    hash = pcg_hash(hash ^ index);
    hash = pcg_hash(hash ^ generation);
    hash = pcg_hash(hash ^ draw);
    return f32(hash >> 8u) * UNIT_SCALE;
}

// field.rs `Attractor::acceleration`.
fn attractor_acceleration(attractor: Attractor, x: vec3<f32>) -> vec3<f32> {
    let dx = attractor.position.x - x.x;
    let dy = attractor.position.y - x.y;
    let dz = attractor.position.z - x.z;
    let distance_squared = max(
        dx * dx + dy * dy + dz * dz + attractor.softening * attractor.softening,
        MIN_DISTANCE_SQUARED,
    );
    let factor = attractor.strength / (distance_squared * sqrt(distance_squared));
    return vec3<f32>(factor * dx, factor * dy, factor * dz);
}

// field.rs `swirl` (the axis arrives normalised).
fn swirl(x: vec3<f32>) -> vec3<f32> {
    let n = params.vortex_axis;
    let rx = x.x - params.vortex_center.x;
    let ry = x.y - params.vortex_center.y;
    let rz = x.z - params.vortex_center.z;
    let along = rx * n.x + ry * n.y + rz * n.z;
    let px = rx - n.x * along;
    let py = ry - n.y * along;
    let pz = rz - n.z * along;
    let factor = params.vortex_strength / (1.0 + (px * px + py * py + pz * pz));
    return vec3<f32>(
        (n.y * rz - n.z * ry) * factor,
        (n.z * rx - n.x * rz) * factor,
        (n.x * ry - n.y * rx) * factor,
    );
}

// field.rs `Field::acceleration`: gravity (or zero), then attractors, vortex, drag, spring.
fn acceleration(x: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    var a = vec3<f32>(0.0);
    if params.gravity_on != 0u {
        a = params.gravity;
    }
    let count = min(params.attractor_count, MAX_ATTRACTORS);
    for (var i = 0u; i < count; i += 1u) {
        a += attractor_acceleration(params.attractors[i], x);
    }
    if params.vortex_on != 0u {
        a += swirl(x);
    }
    if params.drag_on != 0u {
        a += v * -params.drag;
    }
    if params.spring_on != 0u {
        a += (params.spring_anchor - x) * params.spring_stiffness;
    }
    return a;
}

// integrator.rs `advance`.
fn advance(m: Motion, h: f32) -> Motion {
    let x = m.position;
    let v = m.velocity;
    var result = m;
    switch params.integrator {
        case 0u: {
            let a = acceleration(x, v);
            result = Motion(x + v * h, v + a * h);
        }
        case 1u: {
            let v1 = v + acceleration(x, v) * h;
            result = Motion(x + v1 * h, v1);
        }
        case 2u: {
            let a0 = acceleration(x, v);
            let x1 = x + v * h + a0 * (0.5 * h * h);
            let predicted = v + a0 * h;
            let a1 = acceleration(x1, predicted);
            result = Motion(x1, v + (a0 + a1) * (0.5 * h));
        }
        case 3u: {
            let half = 0.5 * h;
            let k1 = acceleration(x, v);
            let x2 = x + v * half;
            let v2 = v + k1 * half;
            let k2 = acceleration(x2, v2);
            let x3 = x + v2 * half;
            let v3 = v + k2 * half;
            let k3 = acceleration(x3, v3);
            let x4 = x + v3 * h;
            let v4 = v + k3 * h;
            let k4 = acceleration(x4, v4);
            let weight = h * SIXTH;
            result = Motion(
                x + (v + v2 * 2.0 + v3 * 2.0 + v4) * weight,
                v + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * weight,
            );
        }
        default: {}
    }
    return result;
}

// field.rs `Ground::apply`.
fn apply_ground(m: Motion) -> Motion {
    var result = m;
    if result.position.y < params.ground_height {
        if result.velocity.y < 0.0 {
            result.velocity.y = -(params.ground_restitution * result.velocity.y);
        }
        result.position.y = params.ground_height;
    }
    return result;
}

// emitter.rs `in_ball`.
fn in_ball(u0: f32, u1: f32, u2: f32) -> vec3<f32> {
    let z = 1.0 - 2.0 * u0;
    let across = sqrt(max(1.0 - z * z, 0.0));
    let turn = TAU * u1;
    let radius = pow(1.0 - u2, ONE_THIRD);
    return vec3<f32>(across * cos(turn) * radius, across * sin(turn) * radius, z * radius);
}

// emitter.rs `in_cone` with `orthonormal_basis` (Duff et al. 2017).
fn in_cone(n: vec3<f32>, cos_max: f32, u0: f32, u1: f32) -> vec3<f32> {
    let cos_theta = 1.0 - u0 * (1.0 - cos_max);
    let sin_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
    let turn = TAU * u1;
    let sign = select(-1.0, 1.0, n.z >= 0.0);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    let tangent = vec3<f32>(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    let bitangent = vec3<f32>(b, sign + n.y * n.y * a, -n.y);
    return tangent * (sin_theta * cos(turn)) + bitangent * (sin_theta * sin(turn)) + n * cos_theta;
}

// emitter.rs `Emitter::spawn`: draws 0, 1, 2 for the position, 3, 4 for the direction.
fn spawn(index: u32, generation: u32) -> Motion {
    let p0 = uniform_draw(index, generation, 0u);
    let p1 = uniform_draw(index, generation, 1u);
    let p2 = uniform_draw(index, generation, 2u);
    var offset = vec3<f32>(0.0);
    if params.emitter_shape == 1u {
        offset = vec3<f32>(p0 * 2.0 - 1.0, p1 * 2.0 - 1.0, p2 * 2.0 - 1.0) * params.emitter_size;
    } else if params.emitter_shape == 2u {
        offset = in_ball(p0, p1, p2) * params.emitter_size;
    }
    let direction = in_cone(
        params.emitter_direction,
        params.emitter_cone_cos,
        uniform_draw(index, generation, 3u),
        uniform_draw(index, generation, 4u),
    );
    return Motion(params.emitter_center + offset, direction * params.emitter_speed);
}

// cloud.rs `Cloud::step` for one particle and one step: motion, ground, age, respawn.
@compute @workgroup_size(64)
fn step_particles(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= params.count || params.dt == 0.0 {
        return;
    }
    let h = params.dt;
    var m = Motion(
        vec3<f32>(position_x[i], position_y[i], position_z[i]),
        vec3<f32>(velocity_x[i], velocity_y[i], velocity_z[i]),
    );
    m = advance(m, h);
    if params.ground_on != 0u {
        m = apply_ground(m);
    }
    var age = ages[i] + h;
    var generation = generations[i];
    if params.emitter_lifetime > 0.0 && age >= params.emitter_lifetime {
        generation += 1u;
        m = spawn(i, generation);
        age = 0.0;
    }
    position_x[i] = m.position.x;
    position_y[i] = m.position.y;
    position_z[i] = m.position.z;
    velocity_x[i] = m.velocity.x;
    velocity_y[i] = m.velocity.y;
    velocity_z[i] = m.velocity.z;
    ages[i] = age;
    generations[i] = generation;
}
