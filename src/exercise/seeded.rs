//! The numbers of a problem, drawn from its seed: the same seed gives the same problem on
//! every machine (the particles' PCG hash, so no platform's random numbers are involved).

use lousa_particles::random::uniform;

/// How many times a maker draws again before it takes its fallback (see
/// [`Seeded::attempt`]).
pub const ATTEMPTS: usize = 64;

/// The random numbers of one seed, taken in order.
pub struct Seeded {
    seed: u32,
    next: u32,
}

impl Seeded {
    pub fn new(seed: u32) -> Self {
        Self { seed, next: 0 }
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        self.next += 1;
        f64::from(uniform(self.seed, 0x5eed, 0, self.next))
    }

    /// One of `options`.
    pub fn pick<T: Copy>(&mut self, options: &[T]) -> T {
        let i = (self.unit() * options.len() as f64) as usize;
        options[i.min(options.len().saturating_sub(1))]
    }

    /// A whole number in `low..=high`.
    pub fn int(&mut self, low: i32, high: i32) -> i32 {
        let span = f64::from(high - low + 1);
        (low + (self.unit() * span) as i32).min(high)
    }

    /// A number in `low..=high` on a grid of `step` (short numbers a student can work with).
    pub fn stepped(&mut self, low: f64, high: f64, step: f64) -> f64 {
        let steps = ((high - low) / step).round() as i32;
        let k = self.int(0, steps);
        let value = low + f64::from(k) * step;
        (value / step).round() * step
    }

    /// Like [`Seeded::stepped`], but never within `gap` of zero.
    pub fn away_from_zero(&mut self, low: f64, high: f64, step: f64, gap: f64) -> f64 {
        let fallback = if high >= gap { high } else { low };
        self.attempt(|seeded| {
            let v = seeded.stepped(low, high, step);
            (v.abs() >= gap).then_some(v)
        })
        .unwrap_or(fallback)
    }

    /// The first of [`ATTEMPTS`] draws that `draw` accepts (a maker keeps the degenerate
    /// cases away this way), or `None`: then the maker's fallback.
    pub fn attempt<T>(&mut self, mut draw: impl FnMut(&mut Self) -> Option<T>) -> Option<T> {
        (0..ATTEMPTS).find_map(|_| draw(self))
    }

    /// A permutation of `0..n` (Fisher–Yates).
    pub fn permutation(&mut self, n: usize) -> Vec<usize> {
        let mut order: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            let j = (self.unit() * (i + 1) as f64) as usize;
            order.swap(i, j.min(i));
        }
        order
    }

    /// A permutation of `0..n` that is not the identity (when n > 1).
    pub fn shuffle(&mut self, n: usize) -> Vec<usize> {
        for _ in 0..16 {
            let p = self.permutation(n);
            if n < 2 || p.iter().enumerate().any(|(i, &j)| i != j) {
                return p;
            }
        }
        (0..n).rev().collect()
    }

    /// `items` in a drawn order other than their own (see [`Seeded::shuffle`]).
    pub fn shuffled<T: Clone>(&mut self, items: &[T]) -> Vec<T> {
        self.shuffle(items.len())
            .into_iter()
            .map(|i| items[i].clone())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_repeat_for_a_seed_and_stay_in_range() {
        let mut a = Seeded::new(7);
        let mut b = Seeded::new(7);
        for _ in 0..200 {
            let (x, y) = (a.stepped(-2.0, 3.0, 0.5), b.stepped(-2.0, 3.0, 0.5));
            assert_eq!(x, y);
            assert!((-2.0..=3.0).contains(&x));
            assert_eq!((x * 2.0).fract(), 0.0);
            let z = a.away_from_zero(-3.0, 3.0, 1.0, 1.0);
            b.away_from_zero(-3.0, 3.0, 1.0, 1.0);
            assert!(z.abs() >= 1.0);
        }
        let p = Seeded::new(3).shuffle(5);
        let mut sorted = p.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, vec![0, 1, 2, 3, 4]);
        assert_ne!(p, sorted);
    }
}
