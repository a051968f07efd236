//! What lies behind the pane on the GPU: the cuboid's faces (§3.3), or a
//! video background in their place, with the light they shed on the wiper
//! blades and on the fog.

use super::faces::Faces;
use super::mips::MipMaker;
use super::resources::plain_texture;
use super::video::{VideoTexture, VIDEO_FORMAT};
use crate::optics::Cuboid;

pub(super) struct BackgroundTextures {
    pub(super) faces: Faces,
    face_mips: MipMaker,
    /// Mip levels of sRGB 2-D textures (a video background's).
    video_mips: MipMaker,
    pub(super) video: Option<VideoTexture>,
    /// Bound where no video background is.
    pub(super) video_stand_in: wgpu::TextureView,
    /// The sky's light on the wiper blades (from the cuboid's top face).
    pub(super) wiper_light: glam::Vec3,
    /// The room's light on the glass (the cuboid's back face), for the fog.
    pub(super) room_light: glam::Vec3,
}

impl BackgroundTextures {
    /// Grey faces until `set_cuboid`.
    pub(super) fn new(device: &wgpu::Device, queue: &wgpu::Queue, sampler: &wgpu::Sampler) -> BackgroundTextures {
        let grey = Cuboid::from_faces(std::array::from_fn(|_| {
            image::RgbaImage::from_pixel(1, 1, image::Rgba([128, 128, 128, 255]))
        }))
        .expect("1×1 faces are valid");
        let face_mips = MipMaker::for_layers(device, VIDEO_FORMAT);
        BackgroundTextures {
            faces: Faces::upload(device, queue, &grey, &face_mips, sampler),
            face_mips,
            video_mips: MipMaker::new(device, VIDEO_FORMAT),
            video: None,
            video_stand_in: plain_texture(device, "video stand-in", VIDEO_FORMAT, (1, 1)),
            wiper_light: glam::Vec3::ZERO,
            room_light: glam::Vec3::ZERO,
        }
    }

    pub(super) fn set_cuboid(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        sampler: &wgpu::Sampler,
        cuboid: &Cuboid,
    ) {
        self.faces = Faces::upload(device, queue, cuboid, &self.face_mips, sampler);
        self.wiper_light = crate::optics::wipers::sky_light(cuboid);
        self.room_light = crate::optics::film::room_light(cuboid);
    }

    pub(super) fn set_video(
        &mut self,
        device: &wgpu::Device,
        sampler: &wgpu::Sampler,
        width: u32,
        height: u32,
        fov_deg: f32,
    ) {
        self.video = Some(VideoTexture::new(
            device,
            width,
            height,
            fov_deg,
            sampler,
            &self.video_mips,
        ));
    }

    /// The video's view, or its stand-in.
    pub(super) fn video_view(&self) -> &wgpu::TextureView {
        self.video.as_ref().map_or(&self.video_stand_in, |v| &v.view)
    }

    /// Makes the video's mip levels when a frame came; true if it did.
    pub(super) fn record(&mut self, enc: &mut wgpu::CommandEncoder) -> bool {
        match self.video.as_mut().filter(|v| v.stale) {
            Some(v) => {
                v.make_levels(enc, &self.video_mips);
                true
            }
            None => false,
        }
    }
}
