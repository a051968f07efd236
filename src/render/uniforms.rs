//! The shaders' uniform blocks as Rust structs, field for field: each is
//! `#[repr(C)]` and `Pod`, written to its buffer whole, and a native test
//! (`tests/shaders.rs`) checks that naga lays out the WGSL struct of the
//! same name with the same size and member offsets, so a field added on
//! one side only cannot shift the others unnoticed.

/// Declares a uniform struct and its member offsets (for the layout test).
macro_rules! uniforms {
    ($(#[$doc:meta])* $name:ident { $($(#[$fdoc:meta])* $field:ident: $ty:ty,)* }) => {
        $(#[$doc])*
        #[repr(C)]
        #[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
        pub struct $name {
            $($(#[$fdoc])* pub $field: $ty,)*
        }

        impl Layout for $name {
            const WGSL_NAME: &'static str = stringify!($name);
            fn members() -> Vec<(&'static str, usize)> {
                vec![$((stringify!($field), std::mem::offset_of!($name, $field)),)*]
            }
        }
    };
}

/// A uniform struct's name in WGSL and its members' byte offsets.
pub trait Layout: bytemuck::Pod {
    const WGSL_NAME: &'static str;
    fn members() -> Vec<(&'static str, usize)>;
}

type Vec4 = [f32; 4];

uniforms! {
    /// `PaneUniforms` of shaders/pane.wgsl: the view through the pane (§3).
    PaneUniforms {
        /// xyz the eye (cm); w tan(fov_y / 2).
        eye: Vec4,
        /// xyz the camera's right; w the aspect.
        right: Vec4,
        /// xyz the camera's up; w 1 = anti-aliased (`optics::Sampling::Covered`).
        up: Vec4,
        /// xyz the camera's forward; w 1 = encode sRGB in the shader.
        fwd: Vec4,
        /// xyz across the pane; w its width (cm).
        pane_u: Vec4,
        /// xyz down the slope; w the pane's height (cm).
        pane_v: Vec4,
        /// xyz the outward normal; w the thickness (cm).
        pane_n: Vec4,
        /// x the glass's index, y the water's, zw the caps texel (cm).
        optics: Vec4,
        /// xyz the cuboid's half extents (cm); w 1 = transparent where dry.
        half: Vec4,
        /// xy the target (px), zw the caps texture (texels).
        sizes: Vec4,
        /// Per face (w, h) in texels, two faces a vec4.
        face_sizes: [Vec4; 3],
        /// xy the faces' layers' size (texels).
        face_layer: Vec4,
        /// Per blade: xy its pivot (pane cm), zw cos and sin of its angle.
        wipers: [Vec4; 2],
        /// x pivot to tip (cm), y rubber length (cm), z blades (0 = none).
        wiper: Vec4,
        /// rgb the sky's light on the blades (linear).
        wiper_light: Vec4,
        /// A video background: x tan(fov_x / 2), y tan(fov_y / 2), z its last
        /// mip level, w 1 = on.
        video: Vec4,
        /// xyz the eye in the cuboid's frame; w the video texels per radian.
        video_eye: Vec4,
        /// x aperture (cm, 0 = pinhole), y focus (cm), z pixels per radian,
        /// w the water picture's last level.
        lens: Vec4,
        /// x 1 = fog or mist on, y the fog's cone (rad), z its backscatter
        /// share, w the mist's rim share.
        film: Vec4,
        /// rgb the room's light on the glass (linear).
        room: Vec4,
        /// Per face its last mip level.
        face_last: [Vec4; 2],
        /// Curved glass (`optics::CurvedSlab`): x S2's ring radius (cm, 0 =
        /// flat), y its meridian radius (cm, 0 = a cylinder), z 1 = the rings
        /// run down the pane.
        curve: Vec4,
        /// rgb what the eye sees where it misses the glass (`View::surround`,
        /// linear); w 1 = there is one.
        surround: Vec4,
    }
}

impl PaneUniforms {
    /// The uniforms the pane without water is drawn from: these, less those
    /// it never reads (the caps texture's sizes, the wipers, the water
    /// picture's last level, the room's light), so that a change in them
    /// alone does not draw it again.
    pub fn dry_key(&self) -> PaneUniforms {
        let mut k = *self;
        k.optics[2..].fill(0.0);
        k.sizes[2..].fill(0.0);
        k.wipers = Default::default();
        k.wiper = Default::default();
        k.wiper_light = Default::default();
        k.lens[3] = 0.0;
        k.room = Default::default();
        k
    }
}

uniforms! {
    /// `CapsUniforms` of shaders/caps.wgsl.
    CapsUniforms {
        /// xy the pane (cm), zw a texel (cm), in a (across) and b (down).
        pane_texel: Vec4,
        /// x the height (cm) that maps to depth 0, y how far beyond its
        /// footprint a texel keeps a cap (cm).
        misc: Vec4,
    }
}

uniforms! {
    /// `LatticeUniforms` of shaders/lattice.wgsl.
    LatticeUniforms {
        /// xy the target (px), zw the lattice (points).
        sizes: Vec4,
        /// x 1 = encode sRGB in the shader.
        misc: Vec4,
    }
}
