//! The order a view's pass draws in: every draw belongs to one phase, and the renderer walks
//! [`PHASES`] (rerun's `DrawPhase` is the model).

/// One step of a view's pass.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Phase {
    /// Opaque meshes, grouped by mesh.
    Opaque,
    /// Opaque meshes that receive shadows (they mark the stencil).
    Receivers,
    /// Lines and points that the depth buffer hides.
    DepthTestedOverlays,
    /// The particle cloud.
    Particles,
    /// Darkening planar shadows, then the resolve that applies their sum.
    DarkeningShadows,
    /// Tinted planar shadows (blended colours).
    TintedShadows,
    /// Translucent meshes, back to front.
    Translucent,
    /// Lines and points drawn over everything.
    OnTopOverlays,
}

/// The phases in the order they are drawn: what is opaque first, so that shadows find the
/// receivers' stencil and translucent meshes blend over everything solid; marks on top last.
pub const PHASES: [Phase; 8] = [
    Phase::Opaque,
    Phase::Receivers,
    Phase::DepthTestedOverlays,
    Phase::Particles,
    Phase::DarkeningShadows,
    Phase::TintedShadows,
    Phase::Translucent,
    Phase::OnTopOverlays,
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_phase_is_drawn_once_and_shadows_come_after_their_receivers() {
        for phase in [
            Phase::Opaque,
            Phase::Receivers,
            Phase::DepthTestedOverlays,
            Phase::Particles,
            Phase::DarkeningShadows,
            Phase::TintedShadows,
            Phase::Translucent,
            Phase::OnTopOverlays,
        ] {
            assert_eq!(
                PHASES.iter().filter(|p| **p == phase).count(),
                1,
                "{phase:?}"
            );
        }
        let at = |phase| PHASES.iter().position(|p| *p == phase);
        assert!(at(Phase::Receivers) < at(Phase::DarkeningShadows));
        assert!(at(Phase::DarkeningShadows) < at(Phase::TintedShadows));
        assert!(at(Phase::TintedShadows) < at(Phase::Translucent));
        assert_eq!(at(Phase::OnTopOverlays), Some(PHASES.len() - 1));
    }
}
