//! [`Mailbox`]: "perform the computation once, mark the object" (lecture
//! 11, "Preventing repeated computation").

/// One mark per item in caller memory: the number of the last ray that
/// tested the item. An item that overlaps several grid cells or octree
/// leaves is then tested once per ray.
#[derive(Debug)]
pub struct Mailbox<'a> {
    marks: &'a mut [u32],
    ray: u32,
}

impl<'a> Mailbox<'a> {
    /// A mailbox over `marks` (one element per item; items past the end are
    /// never marked and so are tested every time they are met).
    pub fn new(marks: &'a mut [u32]) -> Self {
        marks.fill(0);
        Self { marks, ray: 0 }
    }

    /// Starts a new ray: every item is unmarked.
    pub fn next_ray(&mut self) {
        self.ray = self.ray.wrapping_add(1);
        if self.ray == 0 {
            // After 2^32 rays the numbers repeat: clear once and go on.
            self.marks.fill(0);
            self.ray = 1;
        }
    }

    /// `true` when `item` has not been tested by the current ray, and marks it.
    pub fn first_visit(&mut self, item: usize) -> bool {
        match self.marks.get_mut(item) {
            Some(m) if *m == self.ray => false,
            Some(m) => {
                *m = self.ray;
                true
            }
            None => true,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marks_per_ray() {
        let mut m = [7u32; 3];
        let mut b = Mailbox::new(&mut m);
        b.next_ray();
        assert!(b.first_visit(1) && !b.first_visit(1) && b.first_visit(2) && b.first_visit(9) && b.first_visit(9));
        b.next_ray();
        assert!(b.first_visit(1));
        b.ray = u32::MAX;
        b.next_ray();
        assert!(b.first_visit(1) && !b.first_visit(1));
    }
}
