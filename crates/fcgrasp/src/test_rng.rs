//! The deterministic test randomness of the unit tests and of `tests/` (which include this file
//! with `#[path]`): xorshift64 (shifts 13, 7, 17), the top 53 bits as a uniform in [0, 1).

use glam::{DMat3, DVec3};

/// xorshift64: a seed gives the same stream on every machine.
pub struct Rng(pub u64);

#[allow(dead_code)]
impl Rng {
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in the cube [−1, 1)³.
    pub fn vec3(&mut self) -> DVec3 {
        DVec3::new(
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
        )
    }

    /// A unit vector, uniform on the sphere (rejection from the shell 0.1 < |v| < 1).
    pub fn dir3(&mut self) -> DVec3 {
        loop {
            let v = self.vec3();
            if v.length() > 0.1 && v.length() < 1.0 {
                return v.normalize();
            }
        }
    }

    /// A rotation about a random axis by a random angle.
    pub fn rotation(&mut self) -> DMat3 {
        DMat3::from_axis_angle(self.dir3(), self.range(0.0, std::f64::consts::TAU))
    }
}
