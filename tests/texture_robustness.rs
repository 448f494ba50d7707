//! No input makes the texture code panic or overflow: extreme coordinates,
//! levels of detail, vectors and sizes (debug builds check overflow).

use fixel::prelude::*;
use fixel::texture::bump::{perturb_normal, HeightMap};
use fixel::texture::cube::CubeFace;
use fixel::texture::environment::{reflect, sphere_map_direction, sphere_map_uv};
use fixel::texture::lod::lod_from_derivatives;
use fixel::texture::parametrize::{BoxMap, Cylindrical, Parametrization, Planar, Spherical};
use fixel::texture::{AddressMode, Filter, MipChain, MipFilter, Sampler, Texture};
use proptest::prelude::*;

fn any_fx() -> impl Strategy<Value = Fx> {
    prop_oneof![
        any::<i32>().prop_map(Fx::from_bits),
        Just(Fx::MIN),
        Just(Fx::MAX),
        Just(Fx::ZERO),
        (-4i32 << 16..4 << 16).prop_map(Fx::from_bits),
    ]
}

fn any_vec3() -> impl Strategy<Value = Vec3> {
    (any_fx(), any_fx(), any_fx()).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn any_mode() -> impl Strategy<Value = AddressMode> {
    prop_oneof![
        Just(AddressMode::Repeat),
        Just(AddressMode::ClampToEdge),
        Just(AddressMode::MirroredRepeat),
        Just(AddressMode::ClampToBorder),
    ]
}

proptest! {
    #[test]
    fn sampling_never_panics(u in any_fx(), v in any_fx(), lod in any_fx(), bias in any_fx(),
                             mu in any_mode(), mv in any_mode(), w in 1u32..9, h in 1u32..9, linear in any::<bool>()) {
        let texels: Vec<Rgba8888> = (0..w * h).map(|k| Rgba8888::new(k as u8, 1, 2, 3)).collect();
        let chain = MipChain::single(Texture::from_colors(&texels, w, h).unwrap());
        let f = if linear { Filter::Linear } else { Filter::Nearest };
        for mip in [MipFilter::None, MipFilter::Nearest, MipFilter::Linear] {
            let s = Sampler::NEAREST.with_address(mu, mv).with_filters(f, f).with_mip(mip).with_lod_bias(bias)
                .with_lod_clamp(Fx::MIN, Fx::MAX);
            let _ = s.sample(&chain, u, v, lod);
        }
        let map = HeightMap::new(*chain.base());
        let _ = map.gradient(u, v);
    }

    #[test]
    fn geometry_helpers_never_panic(p in any_vec3(), n in any_vec3(), t in any_vec3(), a in any_fx(), b in any_fx()) {
        let _ = CubeFace::project(p);
        let _ = CubeFace::PosX.direction(a, b);
        let _ = sphere_map_uv(p);
        let _ = sphere_map_direction(a, b);
        let _ = reflect(p, n);
        let _ = perturb_normal(n, t.extend(a), (a, b), b);
        let _ = lod_from_derivatives((a, b), (b, a), 4096, 1);
        let _ = Spherical { centre: t }.uv(p, n);
        let _ = Cylindrical { centre: t, height: a }.uv(p, n);
        let _ = BoxMap { centre: t, half_size: n }.uv(p, n);
        if let Some(m) = Planar::from_box(0, t, n) {
            let _ = m.uv(p, n);
        }
    }
}

proptest! {
    #[test]
    fn shaders_never_panic(v in proptest::array::uniform12(any_fx()), lod_pixel in any::<bool>()) {
        use fixel::shaders::*;
        use fixel::texture::environment::CubeMap;
        use fixel::texture::lod::LodMode;
        use fixel::texture::procedural::Noise;
        let texels = [Rgba8888::WHITE, Rgba8888::BLACK, Rgba8888::TRANSPARENT, Rgba8888::new(1, 2, 3, 4)];
        let t = Texture::from_colors(&texels, 2, 2).unwrap();
        let f = Fragment::new(0, 0, fixel::target::Depth(0), true, v);
        let lod = if lod_pixel { LodMode::PerPixel } else { LodMode::PerTriangle };
        for lit in [LitColor::White, LitColor::Intensity(11), LitColor::Rgb(10), LitColor::Rgba(usize::MAX)] {
            let s = TextureShader::new(MipChain::single(t), Sampler::TRILINEAR).with_uv(10).with_lit(lit).with_lod(lod);
            let _ = FragmentShader::<12>::shade(&s, &f);
        }
        let _ = FragmentShader::<12>::shade(&EnvironmentShader::new(CubeMap { faces: [t; 6], sampler: Sampler::BILINEAR }), &f);
        use fixel::color::RgbFx;
        use fixel::lighting::{Light, Lights, Material, Specular};
        let lights = Lights::<1>::from_slice(Specular::Phong, &[Light::directional(Vec3::new(v[1], v[2], v[3]), RgbFx::splat(v[8]))]).unwrap();
        let bump = BumpShader {
            height: HeightMap::new(t),
            strength: v[0],
            lights: &lights,
            material: Material { ambient: RgbFx::splat(v[4]), diffuse: RgbFx::splat(v[5]), specular: RgbFx::splat(v[6]), shininess: 200, alpha: v[9] },
        };
        let _ = bump.shade(&f);
        let noise = Noise { scale: v[7], octaves: 8, seed: 1, a: Rgba8888::BLACK, b: Rgba8888::WHITE };
        let _ = FragmentShader::<12>::shade(&ProceduralShader::new(noise), &f);
    }
}

#[test]
fn absurd_sizes_are_errors() {
    let d = [Rgba8888::TRANSPARENT; 4];
    assert_eq!(
        Texture::with_stride(&d, fixel::texture::Typed::new(), 2, 2, usize::MAX).err(),
        Some(Error::InvalidDimensions)
    );
    assert_eq!(Texture::from_colors(&d, 4097, 1).err(), Some(Error::InvalidDimensions));
}
