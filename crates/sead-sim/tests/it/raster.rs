//! Rasterising the SVG outputs with resvg: proof that a picture renders, and a way to look
//! at it (set `SEAD_TEST_PNG_DIR` to a directory to get every rasterised picture as PNG).

use resvg::{tiny_skia, usvg};

/// Rasterises `svg` at its own size and returns the pixels; panics when it does not parse.
pub fn rasterise(name: &str, svg: &str) -> tiny_skia::Pixmap {
    let tree = usvg::Tree::from_str(svg, &usvg::Options::default())
        .unwrap_or_else(|e| panic!("{name}: not a valid SVG: {e}"));
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .unwrap_or_else(|| panic!("{name}: empty picture"));
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    if let Some(dir) = std::env::var_os("SEAD_TEST_PNG_DIR") {
        let path = std::path::Path::new(&dir).join(format!("{name}.png"));
        pixmap.save_png(&path).unwrap();
    }
    pixmap
}

/// Fraction of the pixels of `pixmap` that are not (nearly) white.
pub fn inked_fraction(pixmap: &tiny_skia::Pixmap) -> f64 {
    let pixels = pixmap.pixels();
    let inked = pixels
        .iter()
        .filter(|p| p.red() < 240 || p.green() < 240 || p.blue() < 240)
        .count();
    inked as f64 / pixels.len().max(1) as f64
}

/// Rasterises `svg` and checks that it draws something, but does not fill the picture.
pub fn assert_renders(name: &str, svg: &str) {
    let pixmap = rasterise(name, svg);
    let inked = inked_fraction(&pixmap);
    assert!(
        (0.005..0.9).contains(&inked),
        "{name}: {:.1} % of the pixels are inked",
        inked * 100.0
    );
}
