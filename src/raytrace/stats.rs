//! [`RayStats`]: what a render cost, counted (not timed).

/// Counters of ray casting work, to compare acceleration structures.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayStats {
    /// Rays cast (primary, secondary and shadow).
    pub rays: u64,
    /// Shadow rays among them.
    pub shadow_rays: u64,
    /// Ray-primitive intersection tests.
    pub primitive_tests: u64,
    /// Ray-box tests (bounding volumes and octree nodes).
    pub box_tests: u64,
    /// Grid cells visited.
    pub cells: u64,
}

impl RayStats {
    /// Adds another set of counters.
    pub fn accumulate(&mut self, o: &RayStats) {
        self.rays += o.rays;
        self.shadow_rays += o.shadow_rays;
        self.primitive_tests += o.primitive_tests;
        self.box_tests += o.box_tests;
        self.cells += o.cells;
    }

    /// The work done since `before` was taken (field-wise difference).
    #[must_use]
    pub fn since(&self, before: &RayStats) -> RayStats {
        RayStats {
            rays: self.rays.saturating_sub(before.rays),
            shadow_rays: self.shadow_rays.saturating_sub(before.shadow_rays),
            primitive_tests: self.primitive_tests.saturating_sub(before.primitive_tests),
            box_tests: self.box_tests.saturating_sub(before.box_tests),
            cells: self.cells.saturating_sub(before.cells),
        }
    }

    /// Primitive tests per ray (0 when no ray was cast).
    #[must_use]
    pub fn tests_per_ray(&self) -> f32 {
        if self.rays == 0 {
            0.0
        } else {
            self.primitive_tests as f32 / self.rays as f32
        }
    }
}
