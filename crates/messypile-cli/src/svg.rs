//! A picture of a laid-out pile: top view and side view, each item's
//! outline shaded by its height, so a person sees the pile at a glance.

use messypile::polygon::convex_hull_indices;
use messypile::{Item, Pose3, Vec2, Vec3};
use std::fmt::Write as _;

/// The 8 world corners of an item's box under its pose.
fn world_corners(item: &Item, pose: Pose3) -> [Vec3; 8] {
    item.bbox.corners().map(|c| pose.transform_point(c))
}

/// Convex hull of 2D points, in order (the engine's monotone chain).
fn hull(pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    let v: Vec<Vec2> = pts.iter().map(|&(x, y)| Vec2::new(x, y)).collect();
    convex_hull_indices(&v).into_iter().map(|i| pts[i]).collect()
}

/// A colour from blue-grey (low) to warm white (high), `t` in [0, 1].
fn shade(t: f64) -> String {
    let t = t.clamp(0.0, 1.0);
    let lerp = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
    format!("#{:02x}{:02x}{:02x}", lerp(70.0, 255.0), lerp(90.0, 244.0), lerp(140.0, 214.0))
}

/// One picture of a pile.
pub struct Picture<'a> {
    /// Title line.
    pub title: String,
    /// Items and poses.
    pub items: &'a [Item],
    /// Their poses.
    pub poses: &'a [Pose3],
    /// Items to outline in red (e.g. intersecting ones).
    pub highlight: &'a [bool],
}

/// Draws one or more pictures side by side into one SVG document.
#[must_use]
pub fn render(pictures: &[Picture<'_>]) -> String {
    const PANEL_W: f64 = 520.0;
    const TOP_H: f64 = 420.0;
    const SIDE_H: f64 = 170.0;
    const PAD: f64 = 20.0;
    let width = PANEL_W * pictures.len() as f64;
    let height = 40.0 + TOP_H + SIDE_H + 3.0 * PAD;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="sans-serif">"#
    );
    let _ = writeln!(s, r##"<rect width="100%" height="100%" fill="#f4f1ea"/>"##);
    for (k, pic) in pictures.iter().enumerate() {
        let x0 = PANEL_W * k as f64;
        draw_panel(&mut s, pic, x0, PANEL_W, TOP_H, SIDE_H, PAD);
    }
    s.push_str("</svg>\n");
    s
}

fn draw_panel(s: &mut String, pic: &Picture<'_>, x0: f64, w: f64, top_h: f64, side_h: f64, pad: f64) {
    let corners: Vec<[Vec3; 8]> = pic.items.iter().zip(pic.poses).map(|(i, &p)| world_corners(i, p)).collect();
    let (mut lo, mut hi) = (Vec3::new(f64::MAX, f64::MAX, f64::MAX), Vec3::new(f64::MIN, f64::MIN, f64::MIN));
    for c in corners.iter().flatten() {
        lo = lo.min(*c);
        hi = hi.max(*c);
    }
    if corners.is_empty() {
        lo = Vec3::ZERO;
        hi = Vec3::new(0.1, 0.01, 0.1);
    }
    let ymax = hi.y.max(1e-6);
    let _ = writeln!(s, r#"<text x="{}" y="26" font-size="15">{}</text>"#, x0 + pad, escape(&pic.title));
    // Top view: world X right, world Z down (as seen from above).
    let span = (hi.x - lo.x).max(hi.z - lo.z).max(1e-3);
    let scale = ((w - 2.0 * pad) / span).min((top_h - 2.0 * pad) / span);
    let (ox, oz) = (x0 + pad + 0.5 * (w - 2.0 * pad - scale * (hi.x - lo.x)), 40.0 + pad);
    let _ = writeln!(
        s,
        r##"<text x="{}" y="{}" font-size="11" fill="#555">top view (from +Y)</text>"##,
        x0 + pad,
        oz + 4.0
    );
    let mut order: Vec<usize> = (0..corners.len()).collect();
    // Draw low items first so higher ones cover them, as seen from above.
    order.sort_by(|&a, &b| {
        let ya = corners[a].iter().map(|c| c.y).fold(f64::MIN, f64::max);
        let yb = corners[b].iter().map(|c| c.y).fold(f64::MIN, f64::max);
        ya.total_cmp(&yb).then(a.cmp(&b))
    });
    for &i in &order {
        let c = &corners[i];
        let top_y = c.iter().map(|p| p.y).fold(f64::MIN, f64::max);
        let pts = hull(c.iter().map(|p| (ox + scale * (p.x - lo.x), oz + 10.0 + scale * (p.z - lo.z))).collect());
        poly(s, &pts, &shade(top_y / ymax), pic.highlight.get(i).copied().unwrap_or(false));
    }
    // Side view: world X right, Y up, heights exaggerated so a deck shows.
    let side_top = 40.0 + top_h + pad;
    let vscale = ((side_h - 2.0 * pad) / ymax).min(scale * 4.0);
    let base = side_top + side_h - pad;
    let exaggeration = vscale / scale;
    let _ = writeln!(
        s,
        r##"<text x="{}" y="{}" font-size="11" fill="#555">side view (from +Z), heights ×{:.1}; top {:.2} mm</text>"##,
        x0 + pad,
        side_top + 4.0,
        exaggeration,
        ymax * 1000.0
    );
    let _ = writeln!(
        s,
        r##"<line x1="{}" y1="{base}" x2="{}" y2="{base}" stroke="#333" stroke-width="1"/>"##,
        x0 + pad,
        x0 + w - pad
    );
    for &i in &order {
        let c = &corners[i];
        let top_y = c.iter().map(|p| p.y).fold(f64::MIN, f64::max);
        let pts = hull(c.iter().map(|p| (ox + scale * (p.x - lo.x), base - vscale * p.y)).collect());
        poly(s, &pts, &shade(top_y / ymax), pic.highlight.get(i).copied().unwrap_or(false));
    }
}

fn poly(s: &mut String, pts: &[(f64, f64)], fill: &str, red: bool) {
    let mut d = String::new();
    for (k, (x, y)) in pts.iter().enumerate() {
        let _ = write!(d, "{}{:.2},{:.2}", if k == 0 { "" } else { " " }, x, y);
    }
    let stroke = if red { "#d01010" } else { "#2a2a2a" };
    let sw = if red { 1.6 } else { 0.6 };
    let _ = writeln!(
        s,
        r#"<polygon points="{d}" fill="{fill}" fill-opacity="0.92" stroke="{stroke}" stroke-width="{sw}"/>"#
    );
}

fn escape(t: &str) -> String {
    t.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}
