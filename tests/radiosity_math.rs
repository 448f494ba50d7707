//! Radiosity against the notes' numbers (lecture 14): the three-patch
//! example with the intermediate steps of its table, the hemicube's delta
//! form factors summing to 1, the form factor of two parallel unit squares,
//! reciprocity, and shooting reaching the same solution as gathering.

use fixel::color::RgbFx;
use fixel::math::{fx, Fx, Vec3};
use fixel::radiosity::*;

fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::from_f32(x, y, z)
}

/// The notes' three patches: E = (0, 5, 0), R = (0.5, 0.5, 0.2), unit areas.
fn three_patches() -> [Patch; 3] {
    let unit = [v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(1.0, 1.0, 0.0), v(0.0, 1.0, 0.0)];
    let p = |e: f32, r: f32| Patch::new(unit, RgbFx::splat(fx(r)), RgbFx::splat(fx(e)));
    [p(0.0, 0.5), p(5.0, 0.5), p(0.0, 0.2)]
}

/// F_01 = 0.2, F_02 = 0.1, F_10 = 0.2, F_12 = 0.3, F_20 = 0.1, F_21 = 0.3.
const F: [f64; 9] = [0.0, 0.2, 0.1, 0.2, 0.0, 0.3, 0.1, 0.3, 0.0];

fn close(b: &[RgbFx], want: [f64; 3], tol: f64) -> bool {
    b.iter().zip(want).all(|(c, w)| (c.r.to_num::<f64>() - w).abs() <= tol && c.r == c.g && c.g == c.b)
}

#[test]
fn three_patch_example_of_the_notes() {
    let patches = three_patches();
    let mut data = [0u32; 9];
    let f = FormFactors::from_f64(3, &mut data, &F).unwrap();
    // The table: B^k from B^(k-1) (B0 <- 0.1 B1 + 0.05 B2, B1 <- 5 + 0.1 B0 +
    // 0.15 B2, B2 <- 0.02 B0 + 0.06 B1).
    let table = [[0.0, 5.0, 0.0], [0.5, 5.0, 0.3], [0.515, 5.095, 0.31]];
    let mut b = [RgbFx::BLACK; 3];
    for (k, want) in table.iter().enumerate() {
        let mut next = [RgbFx::BLACK; 3];
        jacobi_step(&f, &patches, &b, &mut next).unwrap();
        b = next;
        assert!(close(&b, *want, 1e-4), "step {}: {b:?}", k + 1);
    }
    // Gauss-Seidel from 0 converges to the solution of the three equations,
    // (0.52583, 5.10006, 0.31652); the notes quote "0.53, 5.07 and 0.31"
    // (their 5.07 is 5.10 to two places: B1 = 5 + 0.1 B0 + 0.15 B2 > 5.09).
    let mut b = [RgbFx::BLACK; 3];
    let mut seen = Vec::new();
    gauss_seidel(&f, &patches, &mut b, 30, |k, s| seen.push((k, s[1]))).unwrap();
    assert_eq!(seen.len(), 30);
    assert!(close(&b, [0.525832, 5.100061, 0.316520], 2e-4), "{b:?}");
    assert!(close(&b, [0.53, 5.07, 0.31], 0.035));
    // The first Gauss-Seidel sweep already uses B1 = 5 for B2: 0.3.
    let mut one = [RgbFx::BLACK; 3];
    gauss_seidel_step(&f, &patches, &mut one).unwrap();
    assert!(close(&one, [0.0, 5.0, 0.3], 1e-4), "{one:?}");
    // Shooting the largest unshot radiosity reaches the same solution
    // (the matrix is symmetric and the areas equal, so F_ji = F_ij).
    let mut data2 = [0u32; 9];
    let mut f2 = FormFactors::from_f64(3, &mut data2, &F).unwrap();
    let (mut rb, mut ru, mut row) = ([RgbFx::BLACK; 3], [RgbFx::BLACK; 3], [0u32; 3]);
    let mut shoot = Shooting::new(&patches, &mut rb, &mut ru, &mut row).unwrap();
    let mut shooters = Vec::new();
    shoot.run(&patches, &mut f2, 40, |k, _| shooters.push(k)).unwrap();
    assert!(shooters.len() >= 10 && shooters[0] == 1);
    assert!(close(shoot.radiosity(), [0.525832, 5.100061, 0.316520], 2e-4), "{:?}", shoot.radiosity());
    // Step 1 shot patch 1 (the emitter).
    let (mut rb, mut ru, mut row) = ([RgbFx::BLACK; 3], [RgbFx::BLACK; 3], [0u32; 3]);
    let mut first = Shooting::new(&patches, &mut rb, &mut ru, &mut row).unwrap();
    assert_eq!(first.step(&patches, &mut f2).unwrap(), Some(1));
    assert!(close(first.radiosity(), [0.5, 5.0, 0.3], 1e-4), "{:?}", first.radiosity());
}

#[test]
fn delta_form_factors_sum_to_one() {
    // The tables integrate the exact kernel over the hemicube with the
    // midpoint rule: the error falls with the resolution; stated tolerance
    // 1e-2 at 16 pixels across, 1e-3 at 64 and above.
    for (total, tol) in [
        (DeltaFormFactors::<8>::new().total(), 1e-2),
        (DeltaFormFactors::<32>::new().total(), 1e-3),
        (DeltaFormFactors::<64>::new().total(), 1e-3),
    ] {
        let t = total as f64 / 2f64.powi(32);
        eprintln!("hemicube delta form factors sum to {t:.6}");
        assert!((t - 1.0).abs() < tol, "{t}");
    }
    // The centre pixel of the top face: |A| / (pi r^4) with r ~ 1.
    let d = DeltaFormFactors::<32>::new();
    let centre = d.top[0][0] as f64 / 2f64.powi(32);
    let r2: f64 = 1.0 + 2.0 * (0.5f64 / 32.0).powi(2);
    let exact = (1.0 / (32.0 * 32.0)) / (std::f64::consts::PI * r2 * r2);
    assert!((centre - exact).abs() < 1e-9, "{centre} vs {exact}");
    // Side pixels at the base plane carry almost nothing (z_p ~ 0).
    // (z_p / r^4: 1/64 / 2^2 against 63/64 / 1.97^2, a ratio of 16.)
    assert!(d.side[0][0] * 15 < d.side[0][31] && d.side[0][0] * 17 > d.side[0][31]);
}

/// An `n x n` subdivided square of side 1 at height `z`, facing `+z` or `-z`.
fn square(z: f32, up: bool, n: u16) -> Surface {
    let c = [v(0.0, 0.0, z), v(1.0, 0.0, z), v(1.0, 1.0, z), v(0.0, 1.0, z)];
    let corners = if up { c } else { [c[0], c[3], c[2], c[1]] };
    Surface { corners, nu: n, nv: n, reflectance: RgbFx::splat(fx(0.5)), emission: RgbFx::BLACK }
}

#[test]
fn parallel_unit_squares() {
    // Two coaxial parallel unit squares at distance 1: the analytic form
    // factor is 0.199825. The hemicube gives F from each patch centre of
    // the lower square to the whole upper one; their area-weighted mean is
    // F between the squares. Stated error: 0.003 with 8 x 8 patches and a
    // hemicube 64 pixels across.
    let surfaces = [square(0.0, true, 8), square(1.0, false, 8)];
    let mut patches = vec![Patch::new([Vec3::ZERO; 4], RgbFx::BLACK, RgbFx::BLACK); 128];
    assert_eq!(mesh_surfaces(&surfaces, &mut patches).unwrap(), 128);
    assert!((patches[0].area.to_num::<f64>() - 1.0 / 64.0).abs() < 1e-6);
    assert_eq!(patches[0].normal, Vec3::Z);
    assert_eq!(patches[64].normal, -Vec3::Z);
    let deltas = DeltaFormFactors::<32>::new();
    let (mut ids, mut depth) = (vec![0u32; 64 * 64], vec![0u32; 64 * 64]);
    let mut cube = Hemicube::new(&deltas, &mut ids, &mut depth, fx(1.0 / 512.0), fx(16.0)).unwrap();
    let mut row = vec![0u32; 128];
    let mut f = 0f64;
    let mut rows = Vec::new();
    for i in 0..64 {
        cube.form_factors(&patches, i, &mut row).unwrap();
        // Coplanar patches of the same square are never seen.
        assert!(row[..64].iter().all(|&x| x == 0));
        let to_top: u64 = row[64..].iter().map(|&x| x as u64).sum();
        f += to_top as f64 / 2f64.powi(32) / 64.0;
        rows.push(row.clone());
    }
    eprintln!("parallel unit squares: F = {f:.5} (analytic 0.19982)");
    assert!((f - 0.199825).abs() < 0.003, "{f}");
    // Reciprocity: F_ji = F_ij A_i / A_j, checked against a hemicube on j.
    let j = 64 + 27;
    cube.form_factors(&patches, j, &mut row).unwrap();
    let (a, b) = (rows[9][j] as f64, row[9] as f64);
    let r = reciprocal(rows[9][j], patches[9].area, patches[j].area) as f64;
    assert_eq!(r, a); // equal areas
    assert!((a - b).abs() / a < 0.05, "F_ij {a} vs F_ji {b}");
    // Unequal areas: F_ji = F_ij * 4 for a patch four times larger.
    assert_eq!(reciprocal(1000, fx(4.0), fx(1.0)), 4000);
    assert_eq!(reciprocal(1000, fx(1.0), Fx::ZERO), 0);
}
