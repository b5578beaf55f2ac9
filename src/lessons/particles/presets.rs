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
