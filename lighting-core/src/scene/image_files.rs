//! Images as files: 8-bit sRGB PNGs, and the GPU-CPU difference as a
//! picture with its own scale bar.

use std::path::Path;

use glam::Vec3;

/// Why an image could not be written.
#[derive(Debug)]
pub enum ImageError {
    /// `pixels` does not hold `width * height` pixels.
    Size {
        width: u32,
        height: u32,
        pixels: usize,
    },
    /// The file could not be created or written.
    Io(String),
}

impl std::fmt::Display for ImageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ImageError::Size {
                width,
                height,
                pixels,
            } => write!(
                f,
                "an image of {width}x{height} needs {} pixels, not {pixels}",
                *width as u64 * *height as u64
            ),
            ImageError::Io(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ImageError {}

/// Writes 8-bit sRGB RGBA pixels, row by row from the top, as a PNG file
/// (an sRGB chunk says how to read them).
///
/// ```
/// let dir = std::env::temp_dir().join("lighting-png-doc");
/// std::fs::create_dir_all(&dir).unwrap();
/// let pixels = vec![[255u8, 128, 0, 255]; 4 * 2];
/// lighting_core::scene::write_png(&dir.join("orange.png"), 4, 2, &pixels).unwrap();
/// assert!(lighting_core::scene::write_png(&dir.join("bad.png"), 4, 3, &pixels).is_err());
/// ```
pub fn write_png(path: &Path, width: u32, height: u32, rgba: &[[u8; 4]]) -> Result<(), ImageError> {
    if rgba.len() as u64 != width as u64 * height as u64 {
        return Err(ImageError::Size {
            width,
            height,
            pixels: rgba.len(),
        });
    }
    let io = |e: &dyn std::fmt::Display| ImageError::Io(format!("{}: {e}", path.display()));
    let file = std::fs::File::create(path).map_err(|e| io(&e))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    let mut w = enc.write_header().map_err(|e| io(&e))?;
    w.write_image_data(bytemuck::cast_slice(rgba))
        .map_err(|e| io(&e))?;
    w.finish().map_err(|e| io(&e))
}

/// The GPU-CPU difference as a picture: each pixel the largest channel
/// difference of the linear colours, amplified so that the largest finite
/// one is white (magenta: a non-finite pixel on either side), above a
/// legend strip: a black-to-white bar labelled `0` and the linear
/// difference white stands for.
#[derive(Clone, Debug, PartialEq)]
pub struct DifferenceImage {
    pub width: u32,
    /// The picture's height: the image's and the legend strip's.
    pub height: u32,
    pub rgba: Vec<[u8; 4]>,
    /// The linear colour difference that is white (0 when the images agree).
    pub scale: f32,
}

/// The legend strip's height in pixels.
pub const LEGEND_HEIGHT: u32 = 14;

/// [`DifferenceImage`] of two images of `width` x `height` linear pixels.
///
/// ```
/// use lighting_core::glam::Vec3;
/// let gpu = vec![Vec3::splat(0.5); 64 * 4];
/// let mut cpu = gpu.clone();
/// cpu[3] = Vec3::new(0.5, 0.5, 0.5 + 1.0e-6);
/// let d = lighting_core::scene::difference_image(&gpu, &cpu, 64, 4);
/// assert_eq!((d.width, d.height), (64, 4 + lighting_core::scene::LEGEND_HEIGHT));
/// assert!(d.scale > 0.9e-6 && d.rgba[3] == [255, 255, 255, 255]);
/// ```
pub fn difference_image(gpu: &[Vec3], cpu: &[Vec3], width: u32, height: u32) -> DifferenceImage {
    let n = width as usize * height as usize;
    let d: Vec<f32> = (0..n)
        .map(|i| match (gpu.get(i), cpu.get(i)) {
            (Some(g), Some(c)) => {
                let d = (*g - *c).abs().max_element();
                if d.is_finite() {
                    d
                } else {
                    f32::INFINITY
                }
            }
            _ => f32::INFINITY,
        })
        .collect();
    let scale = d
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(0.0f32, f32::max);
    let mut rgba: Vec<[u8; 4]> = d
        .iter()
        .map(|&x| {
            if !x.is_finite() {
                [255, 0, 255, 255]
            } else if scale == 0.0 {
                [0, 0, 0, 255]
            } else {
                let v = (x / scale * 255.0).round() as u8;
                [v, v, v, 255]
            }
        })
        .collect();
    rgba.extend(legend(width, scale));
    DifferenceImage {
        width,
        height: height + LEGEND_HEIGHT,
        rgba,
        scale,
    }
}

/// The legend strip: on a dark blue ground, `0`, a black-to-white bar, and
/// the scale, in a 3x5 pixel font drawn twice its size.
fn legend(width: u32, scale: f32) -> Vec<[u8; 4]> {
    let (w, h) = (width as usize, LEGEND_HEIGHT as usize);
    let ground = [20u8, 24, 48, 255];
    let mut px = vec![ground; w * h];
    let mut put = |x: usize, y: usize, c: [u8; 4]| {
        if x < w && y < h {
            px[y * w + x] = c;
        }
    };
    let white = [255u8, 255, 255, 255];
    let text = |put: &mut dyn FnMut(usize, usize, [u8; 4]), x0: usize, s: &str| -> usize {
        let mut x = x0;
        for ch in s.chars() {
            let glyph = glyph(ch);
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..3 {
                    if bits & (4 >> col) != 0 {
                        for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                            put(x + col * 2 + dx, 2 + row * 2 + dy, white);
                        }
                    }
                }
            }
            x += 8;
        }
        x
    };
    let label = format!("{scale:.1e}");
    let after_zero = text(&mut put, 2, "0") + 2;
    let label_w = label.chars().count() * 8;
    let bar_end = w.saturating_sub(label_w + 4);
    if bar_end > after_zero + 4 {
        let span = (bar_end - after_zero) as f32;
        for x in after_zero..bar_end {
            let v = ((x - after_zero) as f32 / span * 255.0).round() as u8;
            for y in 3..h - 3 {
                put(x, y, [v, v, v, 255]);
            }
        }
        text(&mut put, bar_end + 2, &label);
    }
    px
}

/// A 3x5 glyph, a row per entry, the high bit leftmost.
fn glyph(c: char) -> [u8; 5] {
    match c {
        '0' => [7, 5, 5, 5, 7],
        '1' => [2, 6, 2, 2, 7],
        '2' => [7, 1, 7, 4, 7],
        '3' => [7, 1, 7, 1, 7],
        '4' => [5, 5, 7, 1, 1],
        '5' => [7, 4, 7, 1, 7],
        '6' => [7, 4, 7, 5, 7],
        '7' => [7, 1, 1, 1, 1],
        '8' => [7, 5, 7, 5, 7],
        '9' => [7, 5, 7, 1, 7],
        '.' => [0, 0, 0, 0, 2],
        '-' => [0, 0, 7, 0, 0],
        '+' => [0, 2, 7, 2, 0],
        'e' => [0, 7, 7, 4, 7],
        _ => [0; 5],
    }
}
