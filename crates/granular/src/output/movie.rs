//! Movies a slide can play: frames (each `render`'s SVG picture with its caption and colour bar, rasterised by
//! [`super::picture::rgba`]) encoded as a looping GIF with the `gif` crate.

/// A looping GIF of equally sized RGBA `frames`, `fps` frames per second (GIF counts delays in hundredths).
pub fn gif(frames: &[(u32, u32, Vec<u8>)], fps: f64) -> Result<Vec<u8>, gif::EncodingError> {
    let mut out = Vec::new();
    let Some(&(w, h, _)) = frames.first() else { return Ok(out) };
    {
        let mut encoder = gif::Encoder::new(&mut out, w as u16, h as u16, &[])?;
        encoder.set_repeat(gif::Repeat::Infinite)?;
        let delay = (100.0 / fps).round().clamp(2.0, 65_535.0) as u16;
        for (_, _, rgba) in frames {
            let mut pixels = rgba.clone();
            let mut frame = gif::Frame::from_rgba_speed(w as u16, h as u16, &mut pixels, 1);
            frame.delay = delay;
            encoder.write_frame(&frame)?;
        }
    }
    Ok(out)
}
