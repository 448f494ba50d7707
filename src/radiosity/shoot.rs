//! Progressive refinement by shooting (lecture 14, "Shooting patches",
//! "Processing unshot radiosity").

use super::form_factors::{reciprocal, FormFactor};
use super::gather::reflect_share;
use super::{FormFactorRows, Patch};
use crate::color::RgbFx;
use crate::Error;

/// The state of a shooting solution in caller memory: the radiosity `B`,
/// the unshot radiosity `dB` and one form factor row.
///
/// It starts with `B = dB = E` ("initialising all unshot radiosity to zero
/// except emitting patches where dB_i = E_i"). Each [`step`](Self::step)
/// picks the patch with the largest unshot radiosity `dB_i` (its largest
/// channel; the lowest index on ties), gets its row `F_ij` (e.g. from a
/// [`Hemicube`](super::Hemicube) placed on it), and for every other patch
/// adds `R_j F_ji dB_i` to `B_j` and `dB_j`, with `F_ji = F_ij A_i / A_j`
/// by reciprocity; then `dB_i = 0`.
#[derive(Debug)]
pub struct Shooting<'a> {
    radiosity: &'a mut [RgbFx],
    unshot: &'a mut [RgbFx],
    row: &'a mut [FormFactor],
    steps: usize,
}

impl<'a> Shooting<'a> {
    /// Starts a solution for `patches`; every slice needs one element per
    /// patch ([`Error::BufferSize`] otherwise).
    pub fn new(
        patches: &[Patch],
        radiosity: &'a mut [RgbFx],
        unshot: &'a mut [RgbFx],
        row: &'a mut [FormFactor],
    ) -> Result<Self, Error> {
        for len in [radiosity.len(), unshot.len(), row.len()] {
            if len != patches.len() {
                return Err(Error::BufferSize { expected: patches.len(), actual: len });
            }
        }
        for ((b, u), p) in radiosity.iter_mut().zip(unshot.iter_mut()).zip(patches) {
            *b = p.emission;
            *u = p.emission;
        }
        Ok(Self { radiosity, unshot, row, steps: 0 })
    }

    /// The radiosity so far.
    #[must_use]
    pub fn radiosity(&self) -> &[RgbFx] {
        self.radiosity
    }

    /// The unshot radiosity.
    #[must_use]
    pub fn unshot(&self) -> &[RgbFx] {
        self.unshot
    }

    /// Steps taken.
    #[must_use]
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Shoots the largest unshot radiosity; returns the shooting patch, or
    /// `None` when nothing is left to shoot.
    pub fn step<S: FormFactorRows>(&mut self, patches: &[Patch], rows: &mut S) -> Result<Option<usize>, Error> {
        let key = |c: &RgbFx| c.r.max(c.g).max(c.b);
        let Some((i, _)) = self.unshot.iter().enumerate().filter(|(_, u)| key(u) > crate::math::Fx::ZERO).fold(
            None::<(usize, crate::math::Fx)>,
            |best, (k, u)| match best {
                Some((_, m)) if m >= key(u) => best,
                _ => Some((k, key(u))),
            },
        ) else {
            return Ok(None);
        };
        rows.row(patches, i, self.row)?;
        let (db, a_i) = (self.unshot[i], patches[i].area);
        for (j, p) in patches.iter().enumerate() {
            let f_ij = self.row.get(j).copied().unwrap_or(0);
            if j == i || f_ij == 0 {
                continue;
            }
            let d = reflect_share(p.reflectance, reciprocal(f_ij, a_i, p.area), db);
            self.radiosity[j] = self.radiosity[j] + d;
            self.unshot[j] = self.unshot[j] + d;
        }
        self.unshot[i] = RgbFx::BLACK;
        self.steps += 1;
        Ok(Some(i))
    }

    /// `steps` shooting steps (fewer if everything is shot), calling
    /// `after(step, radiosity)` after each so a partial solution can be
    /// displayed.
    pub fn run<S: FormFactorRows>(
        &mut self,
        patches: &[Patch],
        rows: &mut S,
        steps: usize,
        mut after: impl FnMut(usize, &[RgbFx]),
    ) -> Result<(), Error> {
        for _ in 0..steps {
            if self.step(patches, rows)?.is_none() {
                break;
            }
            after(self.steps, self.radiosity);
        }
        Ok(())
    }
}
