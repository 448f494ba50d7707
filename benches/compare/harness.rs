//! The timing harness: renderers behind one trait, interleaved rounds after
//! warm-up, medians of per-frame times.

use std::time::Instant;

/// What a frame's time is measured with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Clock {
    /// CPU time of this thread (`CLOCK_THREAD_CPUTIME_ID`, nanosecond
    /// resolution on Linux): time the thread was descheduled for other
    /// processes does not count, so a shared machine disturbs it far less.
    ThreadCpu,
    /// Wall-clock time (`Instant`).
    Wall,
}

/// A reading of `clock` in milliseconds (arbitrary origin).
fn now_ms(clock: Clock, origin: Instant) -> f64 {
    match clock {
        Clock::ThreadCpu => {
            let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
            // SAFETY: `ts` is a valid, writable timespec; the clock id is a
            // constant Linux supports; on failure `ts` stays zero.
            unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
            ts.tv_sec as f64 * 1e3 + ts.tv_nsec as f64 * 1e-6
        }
        Clock::Wall => origin.elapsed().as_secs_f64() * 1e3,
    }
}

/// What a counting frame found.
#[derive(Clone, Copy, Debug, Default)]
pub struct Counts {
    /// Fragments written (passed the depth test), overdraw included.
    pub fragments: u64,
    /// Distinct pixels whose depth differs from the clear value afterwards.
    pub covered: u64,
}

/// One renderer drawing one scene at one resolution into its own buffers.
pub trait Renderer {
    /// Clears colour and depth.
    fn clear(&mut self);
    /// Draws the scene once (all per-frame vertex work included), no clear.
    fn draw(&mut self);
    /// Clears, draws once with counting, reports. Timed frames carry no
    /// counter (fixel's `DrawStats` are always there, so its timed frames
    /// count too).
    fn count(&mut self) -> Counts;
    /// The colour buffer as 8-bit RGB, row-major (for `--dump`).
    fn rgb(&self) -> Vec<[u8; 3]>;
}

/// How many frames, in how many rounds.
#[derive(Clone, Copy, Debug)]
pub struct Plan {
    /// Interleaved rounds; every renderer draws its frames once per round.
    pub rounds: usize,
    /// Wall time each renderer gets per round (sets its frames per round).
    pub round_ms: f64,
    /// Warm-up frames per renderer before the rounds.
    pub warmup: usize,
    /// The clock frames are timed with.
    pub clock: Clock,
}

/// Medians (ms per frame) over all timed frames.
#[derive(Clone, Copy, Debug)]
pub struct Timing {
    /// Clear + draw.
    pub total: f64,
    /// Draw only.
    pub draw: f64,
    /// Clear only.
    pub clear: f64,
    /// 25th and 75th percentile of draw.
    pub draw_q1: f64,
    pub draw_q3: f64,
}

/// One frame: clear, then draw, timed apart.
fn frame(r: &mut dyn Renderer, clock: Clock, origin: Instant) -> (f64, f64) {
    let t0 = now_ms(clock, origin);
    r.clear();
    let t1 = now_ms(clock, origin);
    r.draw();
    let t2 = now_ms(clock, origin);
    (t1 - t0, t2 - t1)
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let x = (sorted.len() - 1) as f64 * q;
    let (lo, hi) = (x.floor() as usize, x.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (x - lo as f64)
}

fn sorted(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    v
}

/// Times every renderer: warm-up (which also sizes each renderer's frames
/// per round), then `plan.rounds` rounds in which every renderer draws its
/// frames in turn, the order rotating and reversing from round to round so
/// no renderer always follows the same one.
pub fn measure(renderers: &mut [&mut dyn Renderer], plan: Plan) -> Vec<Timing> {
    let n = renderers.len();
    let origin = Instant::now();
    let mut per_round = vec![1usize; n];
    for (r, k) in renderers.iter_mut().zip(per_round.iter_mut()) {
        let mut best = f64::INFINITY;
        for _ in 0..plan.warmup.max(1) {
            let (c, d) = frame(&mut **r, plan.clock, origin);
            best = best.min(c + d);
        }
        *k = ((plan.round_ms / best.max(1e-4)) as usize).clamp(1, 400);
    }
    let mut samples: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = (0..n).map(|_| Default::default()).collect();
    for round in 0..plan.rounds {
        let mut order: Vec<usize> = (0..n).map(|k| (k + round) % n).collect();
        if round % 2 == 1 {
            order.reverse();
        }
        for i in order {
            for _ in 0..per_round[i] {
                let (c, d) = frame(&mut *renderers[i], plan.clock, origin);
                samples[i].0.push(c);
                samples[i].1.push(d);
                samples[i].2.push(c + d);
            }
        }
    }
    samples
        .into_iter()
        .map(|(c, d, t)| {
            let (c, d, t) = (sorted(c), sorted(d), sorted(t));
            Timing {
                total: quantile(&t, 0.5),
                draw: quantile(&d, 0.5),
                clear: quantile(&c, 0.5),
                draw_q1: quantile(&d, 0.25),
                draw_q3: quantile(&d, 0.75),
            }
        })
        .collect()
}
