//! The rail profile: surface height r(x) above its mean (m, positive = a bump) sampled at
//! x_i = x0 + i·dx, with interpolation and windows.

/// An invalid profile.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ProfileError {
    /// Sample spacing not finite or not > 0.
    #[error("sample spacing must be finite and > 0 m, got {0} m")]
    InvalidSpacing(f64),
    /// Profile start position not finite.
    #[error("profile start position must be finite, got {0} m")]
    InvalidStart(f64),
    /// A profile height is not finite.
    #[error("profile height {index} is not finite ({value})")]
    NonFiniteHeight {
        /// Sample index.
        index: usize,
        /// The offending value, m.
        value: f64,
    },
}

/// Rail surface height r(x) above its mean, m (positive = bump), sampled at x_i = x0 + i·dx.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Position of sample 0, m.
    pub x0_m: f64,
    /// Sample spacing, m (> 0).
    pub dx_m: f64,
    /// Heights r(x_i), m.
    pub heights_m: Vec<f64>,
}

impl Profile {
    /// Checked constructor: `x0_m` finite, `dx_m` finite and > 0, all heights finite.
    pub fn new(x0_m: f64, dx_m: f64, heights_m: Vec<f64>) -> Result<Self, ProfileError> {
        if !x0_m.is_finite() {
            return Err(ProfileError::InvalidStart(x0_m));
        }
        if !dx_m.is_finite() || dx_m <= 0.0 {
            return Err(ProfileError::InvalidSpacing(dx_m));
        }
        if let Some((index, &value)) = heights_m.iter().enumerate().find(|(_, h)| !h.is_finite()) {
            return Err(ProfileError::NonFiniteHeight { index, value });
        }
        Ok(Self {
            x0_m,
            dx_m,
            heights_m,
        })
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.heights_m.len()
    }

    /// `true` if the profile has no samples.
    pub fn is_empty(&self) -> bool {
        self.heights_m.is_empty()
    }

    /// Position of sample `i`: x_i = x0 + i·dx, m (also defined for i ≥ len).
    pub fn x_at(&self, i: usize) -> f64 {
        self.x0_m + i as f64 * self.dx_m
    }

    /// Height at position `x_m` (m) by linear interpolation between neighbouring samples:
    /// r(x) = (1 − t) r_i + t r_{i+1}, i = ⌊(x − x0)/dx⌋, t = (x − x0)/dx − i; clamped to the first /
    /// last sample outside [x_0, x_{len−1}]. Returns NaN for an empty profile or a NaN position
    /// (and for a profile whose `dx_m` is not finite and positive).
    pub fn height_at(&self, x_m: f64) -> f64 {
        let n = self.heights_m.len();
        if n == 0 || !self.dx_m.is_finite() || self.dx_m <= 0.0 {
            return f64::NAN;
        }
        let t = (x_m - self.x0_m) / self.dx_m;
        if t.is_nan() {
            return f64::NAN;
        }
        if t <= 0.0 {
            return self.heights_m[0];
        }
        let last = (n - 1) as f64;
        if t >= last {
            return self.heights_m[n - 1];
        }
        // 0 < t < n − 1, so 0 ≤ i ≤ n − 2 and i + 1 is in bounds.
        let i = t.floor() as usize;
        let frac = t - i as f64;
        let (a, b) = (self.heights_m[i], self.heights_m[i + 1]);
        a + frac * (b - a)
    }

    /// Index range of the samples with x in [x_start, x_end) (m). A sample counts as inside when
    /// x_start − ε ≤ x_i < x_end − ε with ε = 1e-6·dx, which absorbs the rounding of x0 + i·dx
    /// so that, e.g., [12, 18) at dx = 0.5 mm gives exactly 12000 samples starting at x = 12 m.
    /// Empty for x_end ≤ x_start, NaN bounds, or a profile whose dx is not finite and positive.
    pub fn window_range(&self, x_start_m: f64, x_end_m: f64) -> core::ops::Range<usize> {
        let n = self.heights_m.len();
        let dx = self.dx_m;
        if !dx.is_finite() || dx <= 0.0 || x_start_m.is_nan() || x_end_m.is_nan() {
            return 0..0;
        }
        if x_end_m <= x_start_m {
            return 0..0;
        }
        let eps = 1e-6 * dx;
        let first_at_or_after = |bound: f64| -> usize {
            // smallest i with x_i ≥ bound − ε, clamped to [0, n]
            let t = ((bound - eps - self.x0_m) / dx).ceil();
            let mut i = if t <= 0.0 {
                0
            } else if t >= n as f64 {
                n
            } else {
                t as usize
            };
            // correct the estimate against the exact definition of x_i (at most a step or two)
            while i > 0 && self.x_at(i - 1) >= bound - eps {
                i -= 1;
            }
            while i < n && self.x_at(i) < bound - eps {
                i += 1;
            }
            i
        };
        let start = first_at_or_after(x_start_m);
        let end = first_at_or_after(x_end_m).max(start);
        start..end
    }

    /// `n` heights every `dx_m` from the first sample, by linear interpolation between the
    /// profile's samples at fractional index t = k·dx_m/self.dx_m; where t lies within 1e-9 of
    /// a sample index the sample itself is taken (so resampling to the profile's own spacing
    /// returns its samples bit for bit). `None` if the profile does not reach the last point or
    /// a spacing is not finite and positive.
    pub fn resampled(&self, dx_m: f64, n: usize) -> Option<Vec<f64>> {
        if !(dx_m.is_finite() && dx_m > 0.0 && self.dx_m.is_finite() && self.dx_m > 0.0) {
            return None;
        }
        let len = self.heights_m.len();
        let ratio = dx_m / self.dx_m;
        let mut out = Vec::with_capacity(n);
        for k in 0..n {
            let t = k as f64 * ratio;
            let i = t.floor();
            let frac = t - i;
            let i = i as usize;
            let h = if frac < 1e-9 {
                *self.heights_m.get(i)?
            } else if frac > 1.0 - 1e-9 {
                *self.heights_m.get(i + 1)?
            } else {
                let (a, b) = (*self.heights_m.get(i)?, *self.heights_m.get(i + 1)?);
                a + frac * (b - a)
            };
            out.push(h);
        }
        (n == 0 || len > 0).then_some(out)
    }

    /// Heights of the samples with x in [x_start, x_end) (m); see [`Profile::window_range`].
    pub fn window(&self, x_start_m: f64, x_end_m: f64) -> &[f64] {
        &self.heights_m[self.window_range(x_start_m, x_end_m)]
    }
}
