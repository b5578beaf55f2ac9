//! The five presets of the assignment and the states the tests open.

/// A preset: its catalog key and the link query it opens.
pub(super) struct Preset {
    pub key: &'static str,
    pub query: &'static str,
}

/// Free fall onto a bouncing ground; an orbit around one attractor; a spring (the linear
/// field, whose step is a matrix); a vortex with drag; a fountain with lifetimes.
pub(super) const PRESETS: [Preset; 5] = [
    Preset {
        key: "preset_free_fall",
        query: "gravity=1&spring=0&ground=1&e=0.7&emit=box&ec=0,4,0&es=2&speed=0&n=2000",
    },
    Preset {
        key: "preset_orbit",
        query: "spring=0&att=1&a1=0,2,0&a1s=20&a1e=0.1&emit=point&ec=3,2,0&es=0&edir=0,0,1&speed=2.58&spread=4&n=500&arrows=1&slice=2",
    },
    Preset {
        key: "preset_spring",
        query: "",
    },
    Preset {
        key: "preset_vortex",
        query: "spring=0&vortex=1&vc=0,0,0&va=0,1,0&vs=4&drag=1&c=0.3&emit=box&ec=0,2,0&es=3&speed=0&n=5000",
    },
    Preset {
        key: "preset_fountain",
        query: "gravity=1&spring=0&ground=1&e=0.5&emit=point&ec=0,0.05,0&edir=0,1,0&speed=9&spread=12&life=2.5&n=5000&dt=0.005",
    },
];

/// Presets, degenerate inputs and the comparison, for the tests.
pub(super) const NOTABLE: &[&str] = &[
    "gravity=1&spring=0&ground=1&e=0.7&emit=box&ec=0,4,0&es=2&speed=0&n=2000&steps=50",
    "spring=0&att=1&a1=0,2,0&a1s=20&a1e=0.1&emit=point&ec=3,2,0&es=0&edir=0,0,1&speed=2.58&spread=4&n=500&steps=100",
    "steps=40",
    "spring=0&vortex=1&vs=4&drag=1&c=0.3&emit=box&es=3&speed=0&n=5000&steps=20",
    "gravity=1&spring=0&ground=1&emit=point&ec=0,0.05,0&speed=9&spread=12&life=2.5&n=5000&dt=0.005&steps=300",
    "dt=0",
    "dt=0&steps=10",
    "n=0",
    "n=0&steps=5",
    "n=1&track=5",
    "k=400&dt=0.5&int=euler&steps=200",
    "spring=0&att=1&a1=0,2,0&a1e=0&emit=point&ec=0,2,0&es=0&speed=0&n=3&steps=3",
    "compare=1&steps=100",
    "compare=1&int=euler&k=100&dt=0.3&steps=50",
    "int=rk4&drag=1&c=0.5",
    "int=verlet&gravity=1",
    "int=euler",
    "vortex=1&va=0,0,0&spring=0",
    "edir=0,0,0&emit=box",
    "life=0.01&steps=20",
    "att=2&a2s=-30&a2e=0&gravity=1&g=0,-1,0&spring=0&steps=20&track=7&axis=y",
    "vortex=1&vc=1,0,1&va=1,1,0&vs=-3&ground=1&e=0&spring=1&k=0&emit=box&es=0&edir=1,0,0&speed=3&spread=0&arrows=0&slice=-1&seed=42",
];
