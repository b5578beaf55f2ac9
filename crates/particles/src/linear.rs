//! One step of a linear field as a 2×2 matrix, its eigenvalues and its stability limit.
//!
//! For a = −k·x − c·v (each axis on its own; a spring's anchor only shifts x), every integrator
//! maps (x, v) to M·(x, v). The step is stable while the spectral radius of M is at most one.

use super::integrator::Integrator;

/// A 2×2 matrix, rows first: `m[row][column]`.
pub type Matrix = [[f64; 2]; 2];

/// A complex number, for eigenvalues.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Complex {
    /// |z|.
    pub fn modulus(self) -> f64 {
        self.re.hypot(self.im)
    }
}

const IDENTITY: Matrix = [[1.0, 0.0], [0.0, 1.0]];

fn product(a: &Matrix, b: &Matrix) -> Matrix {
    [
        [
            a[0][0] * b[0][0] + a[0][1] * b[1][0],
            a[0][0] * b[0][1] + a[0][1] * b[1][1],
        ],
        [
            a[1][0] * b[0][0] + a[1][1] * b[1][0],
            a[1][0] * b[0][1] + a[1][1] * b[1][1],
        ],
    ]
}

fn sum_scaled(a: &Matrix, b: &Matrix, s: f64) -> Matrix {
    [
        [a[0][0] + s * b[0][0], a[0][1] + s * b[0][1]],
        [a[1][0] + s * b[1][0], a[1][1] + s * b[1][1]],
    ]
}

/// M with (x', v') = M·(x, v) for one step h of `integrator` in a = −k·x − c·v, in closed form.
///
/// Velocity Verlet with the velocity predictor v* = v + h·a0:
/// [[1 − kh²/2, h − ch²/2], [−kh + ckh²/2 + k²h³/4, 1 − ch − kh²/2 + c²h²/2 + ckh³/4]]
/// (for c = 0 the textbook [[1 − kh²/2, h], [−kh(1 − kh²/4), 1 − kh²/2]], determinant 1).
/// RK4 is the Taylor polynomial I + hJ + (hJ)²/2 + (hJ)³/6 + (hJ)⁴/24 of e^{hJ}, J = [[0, 1], [−k, −c]].
pub fn step_matrix(integrator: Integrator, k: f64, c: f64, h: f64) -> Matrix {
    match integrator {
        Integrator::ExplicitEuler => [[1.0, h], [-k * h, 1.0 - c * h]],
        Integrator::SemiImplicitEuler => {
            [[1.0 - k * h * h, h * (1.0 - c * h)], [-k * h, 1.0 - c * h]]
        }
        Integrator::VelocityVerlet => {
            let h2 = h * h;
            let h3 = h2 * h;
            [
                [1.0 - 0.5 * k * h2, h - 0.5 * c * h2],
                [
                    -k * h + 0.5 * c * k * h2 + 0.25 * k * k * h3,
                    1.0 - c * h - 0.5 * k * h2 + 0.5 * c * c * h2 + 0.25 * c * k * h3,
                ],
            ]
        }
        Integrator::Rk4 => {
            let step_jacobian = [[0.0, h], [-k * h, -c * h]];
            let mut power = IDENTITY;
            let mut total = IDENTITY;
            for factorial in [1.0, 2.0, 6.0, 24.0] {
                power = product(&power, &step_jacobian);
                total = sum_scaled(&total, &power, 1.0 / factorial);
            }
            total
        }
    }
}

/// The entries of [`step_matrix`] as formulas in k, c and h.
pub fn symbolic(integrator: Integrator) -> [[&'static str; 2]; 2] {
    match integrator {
        Integrator::ExplicitEuler => [["1", "h"], ["-k·h", "1 - c·h"]],
        Integrator::SemiImplicitEuler => [["1 - k·h^2", "h·(1 - c·h)"], ["-k·h", "1 - c·h"]],
        Integrator::VelocityVerlet => [
            ["1 - k·h^2/2", "h - c·h^2/2"],
            [
                "-k·h + c·k·h^2/2 + k^2·h^3/4",
                "1 - c·h - k·h^2/2 + c^2·h^2/2 + c·k·h^3/4",
            ],
        ],
        Integrator::Rk4 => [
            [
                "1 - k·h^2/2 + c·k·h^3/6 + (k^2 - c^2·k)·h^4/24",
                "h - c·h^2/2 + (c^2 - k)·h^3/6 + (2c·k - c^3)·h^4/24",
            ],
            [
                "-k·h + c·k·h^2/2 + (k^2 - c^2·k)·h^3/6 + (c^3·k - 2c·k^2)·h^4/24",
                "1 - c·h + (c^2 - k)·h^2/2 + (2c·k - c^3)·h^3/6 + (k^2 - 3c^2·k + c^4)·h^4/24",
            ],
        ],
    }
}

/// Both eigenvalues of `m` from its trace t and determinant d: t/2 ± sqrt(t²/4 − d), a complex
/// pair t/2 ± i·sqrt(d − t²/4) when the discriminant is negative. The discriminant is computed as
/// ((m00 − m11)/2)² + m01·m10, the same number without the cancellation of t²/4 − d when the two
/// eigenvalues are close.
pub fn eigenvalues(m: &Matrix) -> [Complex; 2] {
    let half_trace = 0.5 * (m[0][0] + m[1][1]);
    let half_difference = 0.5 * (m[0][0] - m[1][1]);
    let discriminant = half_difference * half_difference + m[0][1] * m[1][0];
    if discriminant >= 0.0 {
        let root = discriminant.sqrt();
        [
            Complex {
                re: half_trace + root,
                im: 0.0,
            },
            Complex {
                re: half_trace - root,
                im: 0.0,
            },
        ]
    } else {
        let root = (-discriminant).sqrt();
        [
            Complex {
                re: half_trace,
                im: root,
            },
            Complex {
                re: half_trace,
                im: -root,
            },
        ]
    }
}

/// The largest |λ|: the factor by which the step eventually scales a state.
pub fn spectral_radius(m: &Matrix) -> f64 {
    let [a, b] = eigenvalues(m);
    a.modulus().max(b.modulus())
}

/// Spectral radii up to one plus this count as stable (round-off on undamped methods).
const STABLE_SLACK: f64 = 1e-12;

/// A spectral radius this close to 1 is on the unit circle (round-off of an exact 1).
const ON_THE_CIRCLE: f64 = 1e-9;

/// A discriminant ((m00 − m11)/2)² + m01·m10 this small is a double eigenvalue (round-off
/// of an exact 0; a tiny step's distinct eigenvalues 1 and 1 − c·h still give (c·h/2)²).
const DOUBLE_EIGENVALUE: f64 = 1e-14;

/// Whether repeating the step keeps every state bounded: ρ(A) < 1, or ρ(A) = 1 with the
/// eigenvalues on the unit circle distinct (or A a multiple of the identity). A double
/// eigenvalue on the circle of an A that is not λ·I is defective: Aⁿ grows like n (the
/// undamped symplectic Euler and Verlet at k·h² = 4, both eigenvalues −1).
pub fn is_stable(m: &Matrix) -> bool {
    let rho = spectral_radius(m);
    if rho > 1.0 + STABLE_SLACK {
        return false;
    }
    if rho < 1.0 - ON_THE_CIRCLE {
        return true;
    }
    let half_difference = 0.5 * (m[0][0] - m[1][1]);
    let discriminant = half_difference * half_difference + m[0][1] * m[1][0];
    let scalar = m[0][1].abs() < STABLE_SLACK && m[1][0].abs() < STABLE_SLACK;
    discriminant.abs() > DOUBLE_EIGENVALUE || scalar
}

fn stable(integrator: Integrator, k: f64, c: f64, h: f64) -> bool {
    is_stable(&step_matrix(integrator, k, c, h))
}

/// The stability limit for k, c ≥ 0: every step h below it is stable (see [`is_stable`]);
/// `None` when no positive step is stable, infinity when every step is. At the limit
/// itself a method may be unstable — strictly so for undamped symplectic Euler and Verlet,
/// whose double eigenvalue −1 at h = 2/√k is defective.
///
/// Closed forms: undamped symplectic Euler and Verlet h = 2/√k (trace 2 − kh², determinant 1);
/// undamped RK4 h = 2√2/√k (|R(iy)|² = 1 − y⁶/72 + y⁸/576); undamped explicit Euler none
/// (|λ| = √(1 + kh²) > 1); damped explicit Euler c/k when underdamped (|λ|² = 1 − ch + kh²) and
/// 4/(c + √(c² − 4k)) when overdamped. Every other case is found numerically: steps grow by 5 %
/// until the first unstable one, then 60 bisections close in on the boundary.
pub fn stability_limit(integrator: Integrator, k: f64, c: f64) -> Option<f64> {
    if !(k.is_finite() && c.is_finite()) || k < 0.0 || c < 0.0 {
        return None;
    }
    if k == 0.0 && c == 0.0 {
        return Some(f64::INFINITY);
    }
    match (integrator, c == 0.0) {
        (Integrator::ExplicitEuler, true) => None,
        (Integrator::ExplicitEuler, false) if c * c < 4.0 * k => Some(c / k),
        (Integrator::ExplicitEuler, false) => Some(4.0 / (c + (c * c - 4.0 * k).sqrt())),
        (Integrator::SemiImplicitEuler | Integrator::VelocityVerlet, true) => Some(2.0 / k.sqrt()),
        (Integrator::Rk4, true) => Some(2.0 * std::f64::consts::SQRT_2 / k.sqrt()),
        (_, false) => bisect_limit(integrator, k, c),
    }
}

fn bisect_limit(integrator: Integrator, k: f64, c: f64) -> Option<f64> {
    let scale = k.sqrt() + c;
    let mut low = 1e-6 / scale;
    if !stable(integrator, k, c, low) {
        return None;
    }
    let mut high = low;
    while stable(integrator, k, c, high) {
        low = high;
        high *= 1.05;
        if high > 1e6 / scale {
            return Some(f64::INFINITY);
        }
    }
    for _ in 0..60 {
        let middle = 0.5 * (low + high);
        if stable(integrator, k, c, middle) {
            low = middle;
        } else {
            high = middle;
        }
    }
    Some(low)
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::super::cloud::Cloud;
    use super::super::energy::mean_energy;
    use super::super::field::{Field, Spring};
    use super::*;

    fn field(k: f32, c: f32) -> Field {
        Field {
            spring: Some(Spring {
                anchor: Vec3::ZERO,
                stiffness: k,
            }),
            drag: Some(c),
            ..Field::default()
        }
    }

    /// Column j is the state one step after the unit state e_j, measured with `Cloud::step`.
    fn measured(integrator: Integrator, k: f32, c: f32, h: f32) -> Matrix {
        let mut cloud = Cloud::from_states(&[(Vec3::X, Vec3::ZERO), (Vec3::ZERO, Vec3::X)]);
        cloud.step(&field(k, c), integrator, h, 1);
        let column = |i| (f64::from(cloud.x[i]), f64::from(cloud.vx[i]));
        let ((m00, m10), (m01, m11)) = (column(0), column(1));
        [[m00, m01], [m10, m11]]
    }

    #[test]
    fn matrices_equal_the_map_measured_by_stepping_unit_states() {
        for integrator in Integrator::ALL {
            for (k, c, h) in [
                (4.0, 0.0, 0.1),
                (4.0, 0.5, 0.05),
                (25.0, 1.5, 0.2),
                (0.0, 2.0, 0.3),
            ] {
                let expected = step_matrix(integrator, f64::from(k), f64::from(c), f64::from(h));
                let got = measured(integrator, k, c, h);
                for (row, expected_row) in got.iter().zip(expected) {
                    for (value, expected_value) in row.iter().zip(expected_row) {
                        assert!(
                            (value - expected_value).abs() < 1e-5,
                            "{integrator:?} {k} {c} {h}: {got:?} vs {expected:?}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn rk4_matrix_is_the_expanded_polynomials_of_symbolic() {
        let (k, c, h) = (3.0_f64, 0.7_f64, 0.3_f64);
        let expected = [
            [
                1.0 - k * h.powi(2) / 2.0
                    + c * k * h.powi(3) / 6.0
                    + (k * k - c * c * k) * h.powi(4) / 24.0,
                h - c * h.powi(2) / 2.0
                    + (c * c - k) * h.powi(3) / 6.0
                    + (2.0 * c * k - c.powi(3)) * h.powi(4) / 24.0,
            ],
            [
                -k * h
                    + c * k * h.powi(2) / 2.0
                    + (k * k - c * c * k) * h.powi(3) / 6.0
                    + (c.powi(3) * k - 2.0 * c * k * k) * h.powi(4) / 24.0,
                1.0 - c * h
                    + (c * c - k) * h.powi(2) / 2.0
                    + (2.0 * c * k - c.powi(3)) * h.powi(3) / 6.0
                    + (k * k - 3.0 * c * c * k + c.powi(4)) * h.powi(4) / 24.0,
            ],
        ];
        let got = step_matrix(Integrator::Rk4, k, c, h);
        for (row, expected_row) in got.iter().zip(expected) {
            for (value, expected_value) in row.iter().zip(expected_row) {
                assert!(
                    (value - expected_value).abs() < 1e-14,
                    "{got:?} vs {expected:?}"
                );
            }
        }
    }

    #[test]
    fn eigenvalues_match_closed_forms() {
        let (k, h) = (4.0, 0.1);
        // Explicit Euler, undamped: λ = 1 ± i·h·√k, |λ| = √(1 + kh²).
        let [a, b] = eigenvalues(&step_matrix(Integrator::ExplicitEuler, k, 0.0, h));
        assert!((a.re - 1.0).abs() < 1e-15 && (a.im - h * k.sqrt()).abs() < 1e-15 && b.im == -a.im);
        assert!(
            (spectral_radius(&step_matrix(Integrator::ExplicitEuler, k, 0.0, h))
                - (1.0 + k * h * h).sqrt())
            .abs()
                < 1e-15
        );
        // Symplectic Euler and Verlet, undamped, kh² ≤ 4: on the unit circle, cos θ = 1 − kh²/2.
        for integrator in [Integrator::SemiImplicitEuler, Integrator::VelocityVerlet] {
            let [a, _] = eigenvalues(&step_matrix(integrator, k, 0.0, h));
            assert!(
                (a.modulus() - 1.0).abs() < 1e-14 && (a.re - (1.0 - k * h * h / 2.0)).abs() < 1e-14
            );
            // Beyond kh² = 4 the pair turns real and one leaves the unit circle.
            assert!(spectral_radius(&step_matrix(integrator, k, 0.0, 1.1)) > 1.0);
        }
        // Symplectic Euler with drag: determinant 1 − ch, so an underdamped pair has |λ| = √(1 − ch).
        let c = 0.5;
        let [a, _] = eigenvalues(&step_matrix(Integrator::SemiImplicitEuler, k, c, h));
        assert!(a.im != 0.0 && (a.modulus() - (1.0 - c * h).sqrt()).abs() < 1e-14);
        // RK4, undamped: λ = R(±i·y), y = h√k, R(z) = 1 + z + z²/2 + z³/6 + z⁴/24.
        let y: f64 = h * k.sqrt();
        let [a, _] = eigenvalues(&step_matrix(Integrator::Rk4, k, 0.0, h));
        assert!((a.re - (1.0 - y * y / 2.0 + y.powi(4) / 24.0)).abs() < 1e-14);
        assert!((a.im.abs() - (y - y.powi(3) / 6.0)).abs() < 1e-14);
        // A real pair: explicit Euler overdamped, λ = 1 + h·μ with μ = (−c ± √(c² − 4k))/2.
        let (k, c) = (1.0, 5.0);
        let [a, b] = eigenvalues(&step_matrix(Integrator::ExplicitEuler, k, c, h));
        let root: f64 = (c * c - 4.0 * k).sqrt();
        assert!(
            (a.re - (1.0 + h * (-c + root) / 2.0)).abs() < 1e-14
                && (b.re - (1.0 + h * (-c - root) / 2.0)).abs() < 1e-14
        );
        assert!(a.im == 0.0 && b.im == 0.0);
    }

    #[test]
    fn stability_limits_sit_where_the_spectral_radius_crosses_one() {
        let cases = [(4.0, 0.0), (4.0, 0.5), (4.0, 5.0), (100.0, 3.0), (0.0, 2.0)];
        for integrator in Integrator::ALL {
            for (k, c) in cases {
                let Some(limit) = stability_limit(integrator, k, c) else {
                    assert!(
                        integrator == Integrator::ExplicitEuler && c == 0.0,
                        "{integrator:?} {k} {c}"
                    );
                    assert!(spectral_radius(&step_matrix(integrator, k, c, 1e-4)) > 1.0);
                    continue;
                };
                assert!(
                    limit.is_finite() && limit > 0.0,
                    "{integrator:?} {k} {c}: {limit}"
                );
                assert!(
                    spectral_radius(&step_matrix(integrator, k, c, limit * 0.999)) <= 1.0 + 1e-9,
                    "{integrator:?} {k} {c}"
                );
                assert!(
                    spectral_radius(&step_matrix(integrator, k, c, limit * 1.001)) > 1.0,
                    "{integrator:?} {k} {c}"
                );
            }
        }
        assert_eq!(
            stability_limit(Integrator::SemiImplicitEuler, 4.0, 0.0),
            Some(1.0)
        );
        assert_eq!(
            stability_limit(Integrator::Rk4, 0.0, 0.0),
            Some(f64::INFINITY)
        );
        assert_eq!(stability_limit(Integrator::Rk4, -1.0, 0.0), None);
    }

    #[test]
    fn at_k_h_squared_four_the_undamped_symplectic_step_is_not_stable() {
        // h = 2/√k: trace −2, determinant 1, both eigenvalues −1, and A ≠ −I: Aⁿ grows like n.
        let (k, h) = (4.0, 1.0);
        for integrator in [Integrator::SemiImplicitEuler, Integrator::VelocityVerlet] {
            let a = step_matrix(integrator, k, 0.0, h);
            assert!((spectral_radius(&a) - 1.0).abs() < 1e-12);
            assert!(!is_stable(&a), "{integrator:?} at the limit");
            assert!(is_stable(&step_matrix(integrator, k, 0.0, 0.999 * h)));
            let mut power = a;
            for _ in 1..100 {
                power = multiply(&power, &a);
            }
            let largest = power.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
            assert!(largest > 50.0, "{integrator:?}: A¹⁰⁰ stays at {largest}");
        }
        // On the unit circle with two distinct eigenvalues the state stays bounded.
        let rk4 = step_matrix(Integrator::Rk4, 1.0, 0.0, 2.0 * std::f64::consts::SQRT_2);
        assert!(is_stable(&rk4));
        assert!(
            is_stable(&[[-1.0, 0.0], [0.0, -1.0]]),
            "−I is not defective"
        );
    }

    fn multiply(a: &Matrix, b: &Matrix) -> Matrix {
        let cell = |i: usize, j: usize| a[i][0] * b[0][j] + a[i][1] * b[1][j];
        [[cell(0, 0), cell(0, 1)], [cell(1, 0), cell(1, 1)]]
    }

    #[test]
    fn bisection_agrees_with_the_closed_forms() {
        for (integrator, k, c) in [
            (Integrator::SemiImplicitEuler, 9.0, 0.0),
            (Integrator::Rk4, 9.0, 0.0),
            (Integrator::ExplicitEuler, 9.0, 1.0),
            (Integrator::ExplicitEuler, 1.0, 5.0),
        ] {
            let (Some(closed), Some(numeric)) = (
                stability_limit(integrator, k, c),
                bisect_limit(integrator, k, c),
            ) else {
                panic!("{integrator:?}: no limit");
            };
            assert!(
                (closed - numeric).abs() < 1e-6 * closed,
                "{integrator:?}: {closed} vs {numeric}"
            );
        }
    }

    #[test]
    fn spectral_radius_above_one_is_exactly_when_the_energy_grows() {
        for integrator in Integrator::ALL {
            for (k, c, h) in [
                (4.0, 0.0, 0.1),
                (4.0, 0.0, 1.2),
                (4.0, 0.3, 0.1),
                (4.0, 0.3, 1.5),
                (50.0, 1.0, 0.05),
                (50.0, 1.0, 0.35),
            ] {
                let radius = spectral_radius(&step_matrix(
                    integrator,
                    f64::from(k),
                    f64::from(c),
                    f64::from(h),
                ));
                if (radius - 1.0).abs() < 1e-3 {
                    continue;
                }
                let f = field(k, c);
                let mut cloud = Cloud::from_states(&[(Vec3::X, Vec3::X)]);
                let initial = mean_energy(&cloud, &f, 1).total;
                // Grown: a thousandfold (or overflowed) within 2000 steps.
                let grew = (0..2000).any(|_| {
                    cloud.step(&f, integrator, h, 1);
                    let energy = mean_energy(&cloud, &f, 1).total;
                    energy.is_nan() || energy > 1e3 * initial
                });
                assert_eq!(
                    radius > 1.0,
                    grew,
                    "{integrator:?} {k} {c} {h}: radius {radius}"
                );
            }
        }
    }
}
