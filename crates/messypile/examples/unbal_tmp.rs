use messypile::{layout, Config, Family, Pose3};
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let fam = Family::from_name(&a[1]).unwrap();
    let count: usize = a[2].parse().unwrap();
    let piles: u64 = a[3].parse().unwrap();
    let only: Option<u64> = a.get(4).and_then(|s| s.parse().ok());
    let (mut it_sum, mut conv, mut unb, mut outs, mut times) = (0u32, 0, 0, 0, Vec::new());
    for k in 0..piles {
        if only.is_some_and(|o| o != k) { continue; }
        let base: u64 = std::env::var("BASE").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
        let seed = base.wrapping_add(k).wrapping_mul(0x9E37_79B9).wrapping_add(count as u64);
        let items = fam.generate(count, seed);
        let t = std::time::Instant::now();
        let out = layout(items.clone(), &Config::default()).unwrap();
        times.push(t.elapsed().as_secs_f64() * 1e3);
        let r = out.report.as_ref().unwrap();
        it_sum += r.iterations; conv += r.converged as usize; unb += out.unbalanced.len();
        if std::env::var("ALL").is_ok() {
            let poses: Vec<Pose3> = out.poses().collect();
            let o = messypile::equilibrium::equilibrium_holding(&items, &poses, Default::default(), &out.past_friction).not_in_equilibrium;
            outs += o.len();
            if !o.is_empty() || std::env::var("LIST").is_ok() { println!("PILE k={k} out {:?} unbalanced {:?} iters {} conv {} unsettled {} restarted {} rebased {}", o, out.unbalanced, r.iterations, r.converged, r.unsettled, r.restarted, r.rebased); }
        }
        if out.unbalanced.is_empty() || std::env::var("QUIET").is_ok() { continue; }
        println!("k={k} iters={} conv={} restarted={} rebased={} unsettled={} unbalanced={:?} pf={}", r.iterations, r.converged, r.restarted, r.rebased, r.unsettled, out.unbalanced, out.past_friction.len());
        let poses: Vec<Pose3> = out.poses().collect();
        let eq = messypile::equilibrium::equilibrium_holding(&items, &poses, Default::default(), &out.past_friction);
        println!("   out with pf held: {:?}", eq.not_in_equilibrium.iter().map(|&i| format!("{i}:{:.3}", eq.imbalance[i])).collect::<Vec<_>>());
        for &u in &out.unbalanced {
            let it = &items[u];
            let p = poses[u];
            let up = p.rotation.rotate(messypile::Vec3::Y);
            let tilt = up.y.clamp(-1.0, 1.0).acos().to_degrees();
            let below: Vec<String> = out.items[u].contacts.iter().map(|c| format!("{}:{:.3}", c.below.map_or("T".into(), |b| b.to_string()), c.force)).collect();
            if only.is_some() { detail(&items, &out, u); }
            println!("   {u} {} size {:.1}x{:.1}x{:.1}mm tilt {:.1} y {:.1}mm forces [{}]", it.id, it.bbox.size().x*1e3, it.bbox.size().y*1e3, it.bbox.size().z*1e3, tilt, p.position.y*1e3, below.join(" "));
        }
    }
    times.sort_by(f64::total_cmp);
    println!("SUMMARY piles {piles} iterations {it_sum} converged {conv} unbalanced {unb} out(pf held) {outs} median {:.1} ms total {:.0} ms", times[times.len()/2], times.iter().sum::<f64>());
}
#[allow(dead_code)]
pub fn detail(items: &[messypile::Item], out: &messypile::Layout, u: usize) {
    use messypile::check::{boxes, contacts, CONTACT_TOLERANCE_M};
    let poses: Vec<Pose3> = out.poses().collect();
    let b = boxes(items, &poses);
    let c = poses[u].transform_point(items[u].bbox.center());
    println!("   com {:.3} {:.3} {:.3} mm", c.x*1e3, c.y*1e3, c.z*1e3);
    for f in &out.items[u].contacts {
        println!("   lp: below {:?} at {:.3} {:.3} {:.3} f {:.3} dir {:.3} {:.3} {:.3}", f.below, f.point.x*1e3, f.point.y*1e3, f.point.z*1e3, f.force, f.direction.x, f.direction.y, f.direction.z);
    }
    for ct in contacts(&b, CONTACT_TOLERANCE_M) {
        if ct.b == u || ct.a == Some(u) {
            let pts: Vec<String> = ct.points.iter().map(|p| format!("({:.3},{:.3},{:.3})", p.x*1e3, p.y*1e3, p.z*1e3)).collect();
            println!("   exact: {:?}->{} n {:.3} {:.3} {:.3} sep {:.2e} pts {}", ct.a, ct.b, ct.normal.x, ct.normal.y, ct.normal.z, ct.separation, pts.join(" "));
        }
    }
}
