//! The pile: items in placement order → one 3D rest pose each.
//!
//! Mode [`Mode::Seed`] is the TabletopKit sample's `MessyPile.layoutChildren`
//! (DESIGN §2): centres of mass from the 2D poses ([`crate::mass`]), then for
//! each item in order, the bounded convex hull of the table and the earlier
//! items' top faces ([`crate::support`]), its support plane under the
//! effective centre, and the pose that sits the item's bottom face on that
//! plane.

use crate::believable::{is_thin, layout_alone, layout_believable_from, BelievableReport, ContactForce, PileState};
use crate::check::{separation, Obb, CONTACT_TOLERANCE_M};
use crate::clusters::{apart, clusters, clusters_brute_force};
use crate::error::Error;
use crate::friction::{certify, FrictionCertificate};
use crate::geom::{Plane, Pose2, Pose3, Quat, Vec2, Vec3};
use crate::item::{Item, Pile};
use crate::mass::{footprint_polygon, load_centers, seed_centers_of_mass, SeedMassParams};
use crate::polygon::ConvexPolygon;
use crate::rebase::BottomFace;
use crate::spatial::{bounds3_apart, Grid};
use crate::support::{BoundedConvexHull, Support, SupportSearch};

/// Which solver lays the pile out.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Mode {
    /// The TabletopKit sample, faithfully, limitations included (DESIGN §2):
    /// fast (a 52-card deal in ~0.6 ms), but tilted and thick items may
    /// intersect or float and many piles would not stand.
    Seed,
    /// The default: least potential energy subject to exact
    /// non-penetration (DESIGN §3, [`crate::believable`]). Guarantees no
    /// intersection past 1 µm and nothing floating on every input; every
    /// item in static equilibrium on card piles up to ~100 items, with the
    /// exceptions reported ([`Layout::past_friction`], [`Layout::unbalanced`],
    /// [`BelievableReport::unsettled`]); thick piles (tiles and dice) still
    /// leave items out of equilibrium (README, "What mode believable does
    /// not do yet"). Costs 10–200× mode `seed` (BENCHMARKS.md).
    #[default]
    Believable,
}

impl Mode {
    /// Every mode, in a stable order.
    pub const ALL: [Self; 2] = [Self::Seed, Self::Believable];

    /// The mode's name in the JSON format and on the command line.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Seed => "seed",
            Self::Believable => "believable",
        }
    }

    /// The mode named `name`, if any.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

impl core::fmt::Display for Mode {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// Everything that tunes a layout, with documented defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    /// The solver. Default [`Mode::Believable`].
    pub mode: Mode,
    /// The seed centre-of-mass solver's parameters (inset 0.1, partial
    /// support weight 0.3). Mode `seed` only.
    pub seed_mass: SeedMassParams,
    /// Friction coefficient μ (default 0.5): items of mode `believable`
    /// that contact forces inside friction cones of half-angle `atan μ`
    /// cannot balance would slide, and are reported in
    /// [`Layout::past_friction`].
    pub friction: f64,
    /// Bound on the rounds of sequential linear programming of mode
    /// `believable` (default [`DEFAULT_MAX_ITERATIONS`]); the layout says
    /// whether it converged within it. The vertical-force polish after
    /// convergence may take the rounds left of it and
    /// [`POLISH_ROUNDS`](crate::believable::POLISH_ROUNDS) more; a layout
    /// that reaches the bound unconverged takes
    /// [`CLOSING_ROUNDS`](crate::believable::CLOSING_ROUNDS) more, with
    /// small steps.
    pub max_iterations: u32,
    /// Clip and weigh (mode `seed`), lift and settle (mode `believable`'s
    /// exact passes) only against the items a broad phase
    /// ([`crate::spatial`]) finds overlapping (default true). A pure
    /// optimisation: the layout is bit-identical with it off (tested).
    pub spatial_index: bool,
    /// Mode `believable`: the work each LP round may do, per row and
    /// variable of its LP (default [`DEFAULT_LP_WORK_PER_ROW`]; units:
    /// entries read or written, see [`crate::pile_lp::Budget`]). It bounds
    /// the layout's cost by `max_iterations` × this × the LP's size, which
    /// is at most quadratic in the item count whatever the input; a round
    /// that reaches it stops unsolved (the layout is still free of
    /// intersections and floating items, and reports `optimal: false`).
    /// Lower it to cap a frame's cost. The default is 10× the most any
    /// round used on the report's piles up to 200 items and the 500-card
    /// arrangements (measured: 89 000 on a 200-item mixed pile, 100 000 on
    /// the cold start of a 500-card offset stack).
    pub lp_work_per_row: u32,
}

/// Default of [`Config::friction`]: card on card or felt, roughly.
pub const DEFAULT_FRICTION: f64 = 0.5;

/// Default of [`Config::max_iterations`].
pub const DEFAULT_MAX_ITERATIONS: u32 = 24;

/// Default of [`Config::lp_work_per_row`].
pub const DEFAULT_LP_WORK_PER_ROW: u32 = 1_000_000;

impl Default for Config {
    fn default() -> Self {
        Self {
            mode: Mode::default(),
            seed_mass: SeedMassParams::default(),
            friction: DEFAULT_FRICTION,
            max_iterations: DEFAULT_MAX_ITERATIONS,
            spatial_index: true,
            lp_work_per_row: DEFAULT_LP_WORK_PER_ROW,
        }
    }
}

impl Config {
    /// The defaults with another mode.
    #[must_use]
    pub fn with_mode(mode: Mode) -> Self {
        Self { mode, ..Self::default() }
    }
}

/// How one item came to rest.
#[derive(Clone, Debug, PartialEq)]
pub struct ItemResult {
    /// Its 3D pose.
    pub pose: Pose3,
    /// The centre of mass used (world table point): the seed's effective
    /// centre in mode `seed`, the box centre's projection in `believable`.
    pub center_of_mass: Vec2,
    /// Mode `seed`: what it rests on, and how the descent went.
    pub search: Option<SupportSearch>,
    /// Mode `believable`: the forces holding it up (the LP's multipliers).
    pub contacts: Vec<ContactForce>,
}

/// A laid-out pile.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// The mode that produced it.
    pub mode: Mode,
    /// Per item, in placement order.
    pub items: Vec<ItemResult>,
    /// Mode `believable`: rounds, convergence, lifts.
    pub report: Option<BelievableReport>,
    /// Mode `believable`: items that need more friction than μ to stand,
    /// which a real table would let slide ([`crate::friction`]: no contact
    /// forces inside the friction cones balance them, forces that would
    /// with μ = [`UNLIMITED_FRICTION`](crate::friction::UNLIMITED_FRICTION)),
    /// in placement order.
    pub past_friction: Vec<usize>,
    /// Mode `believable`: items the layout failed to rest, in placement
    /// order: not balanced by any contact forces its certificate found,
    /// even with unlimited friction ([`crate::friction`]; the certificate
    /// is sufficient, not necessary, so an item listed here may yet stand).
    pub unbalanced: Vec<usize>,
    /// Mode `believable`: where a layout of the same pile with more items
    /// can start from ([`layout_from`]).
    pub state: Option<PileState>,
}

impl Layout {
    /// The poses, in placement order.
    pub fn poses(&self) -> impl Iterator<Item = Pose3> + '_ {
        self.items.iter().map(|r| r.pose)
    }
}

/// The pose that puts an item flat on the table at its 2D pose.
#[must_use]
pub fn pose_on_table(item: &Item) -> Pose3 {
    pose_on_plane(item.pose, item.bbox.min.y, Plane::TABLE)
}

/// The seed's `makePoseOnPlane`: the local origin at the plane's height at
/// `(x, z)`, offset along the plane normal by `-min_y` so the bottom face
/// lies on the plane; rotated by the yaw, then by the tilt that turns +Y
/// onto the normal (about the horizontal axis perpendicular to the normal's
/// XZ part).
#[must_use]
pub fn pose_on_plane(pose: Pose2, min_y: f64, plane: Plane) -> Pose3 {
    let yaw = Quat::from_yaw(pose.yaw);
    let n = plane.normal;
    let foot = pose.position().with_y(plane.height_at(pose.position()));
    let tilt = if n == Vec3::Y { Quat::IDENTITY } else { Quat::from_up_to(n).unwrap_or(Quat::IDENTITY) };
    Pose3::new(foot + n * (-min_y), tilt.mul_quat(yaw))
}

/// The top face of a laid-out item: its table projection (a parallelogram,
/// counter-clockwise in `(x, z)` while the item is tilted less than 90°) and
/// its plane. `None` when the projection degenerates (tilted past vertical).
#[must_use]
pub fn top_face(item: &Item, pose: Pose3) -> Option<(ConvexPolygon, Plane)> {
    let b = item.bbox;
    let local = [
        Vec3::new(b.min.x, b.max.y, b.min.z),
        Vec3::new(b.max.x, b.max.y, b.min.z),
        Vec3::new(b.max.x, b.max.y, b.max.z),
        Vec3::new(b.min.x, b.max.y, b.max.z),
    ];
    let world = local.map(|p| pose.transform_point(p));
    let up = pose.up();
    if !(up.y > 0.0) {
        return None;
    }
    let poly = ConvexPolygon::new(&world.map(Vec3::xz)).ok()?;
    Some((poly, Plane::from_point_normal(world[0], up)))
}

/// Lays out a validated pile.
#[must_use]
pub fn layout_pile(pile: &Pile, config: &Config) -> Layout {
    layout_pile_from(None, pile, config)
}

/// Lays out a validated pile, in mode `believable` starting from a previous
/// layout's state ([`PileState`]) for the items the two share: the longest
/// common prefix of their items (same id, 2D pose, box and mass). A
/// cluster ([`crate::clusters`]) of shared items that the previous layout
/// had as it is, with the same configuration, is kept as that layout left
/// it, bit for bit (no new item reaches it). Mode `seed`, a previous layout
/// of mode `seed`, or one sharing no item: the same as [`layout_pile`], bit
/// for bit.
#[must_use]
pub fn layout_pile_from(previous: Option<&Layout>, pile: &Pile, config: &Config) -> Layout {
    match config.mode {
        Mode::Seed => layout_seed(pile.items(), config),
        Mode::Believable => {
            let items = pile.items();
            let ((poses, contacts, report, state), cert) = lay_out_clusters(items, config, previous);
            let FrictionCertificate { past_friction, unbalanced, .. } = cert;
            let items = items
                .iter()
                .zip(poses)
                .zip(contacts)
                .map(|((item, pose), contacts)| ItemResult {
                    pose,
                    center_of_mass: pose.transform_point(item.bbox.center()).xz(),
                    search: None,
                    contacts,
                })
                .collect();
            Layout {
                mode: Mode::Believable,
                items,
                report: Some(report),
                past_friction,
                unbalanced,
                state: Some(state),
            }
        }
    }
}

/// Validates `items` ([`Pile::new`]) and lays them out.
///
/// # Errors
/// The validation error, naming the item and field.
pub fn layout(items: Vec<Item>, config: &Config) -> Result<Layout, Error> {
    let pile = Pile::new(items)?;
    Ok(layout_pile(&pile, config))
}

/// Validates `items` and lays them out starting from `previous` (see
/// [`layout_pile_from`]): for a pile that grew, e.g. a card dropped on it,
/// the items already down start where they rest and on what holds them,
/// so only the new load is solved for.
///
/// ```
/// use messypile::{layout, layout_from, Config, Family, Mode};
///
/// let config = Config::with_mode(Mode::Believable);
/// let deal = Family::Deal.generate(20, 7);
/// let before = layout(deal[..19].to_vec(), &config).unwrap();
/// let after = layout_from(&before, deal, &config).unwrap();
/// assert_eq!(after.report.unwrap().reused, 19);
/// ```
///
/// # Errors
/// The validation error, naming the item and field.
pub fn layout_from(previous: &Layout, items: Vec<Item>, config: &Config) -> Result<Layout, Error> {
    let pile = Pile::new(items)?;
    Ok(layout_pile_from(Some(previous), &pile, config))
}

/// The seed's bounded convex hull for item `index`: its flat footprint and
/// the top faces of `items[..index]` under `poses[..index]`, clipped and
/// lifted. `None` when no earlier item's top face overlaps the footprint
/// (the item then lies flat on the table), for item 0, or when `index` is
/// out of range. Exposed so tests, checks and debug overlays can look at
/// exactly the candidate points the seed used.
#[must_use]
pub fn seed_support_hull(items: &[Item], poses: &[Pose3], index: usize) -> Option<BoundedConvexHull> {
    if index == 0 || index >= items.len() || poses.len() < index {
        return None;
    }
    let tops: Vec<_> = items[..index].iter().zip(poses).map(|(i, &p)| top_face(i, p)).collect();
    let mut hull = None;
    fill_seed_hull(&mut hull, &items[index], &tops, None).then_some(())?;
    hull
}

/// Fills `hull` (reusing its allocation) for `item` over the earlier items'
/// top faces — only those listed in `candidates` (ascending) when given;
/// returns whether any face overlapped.
fn fill_seed_hull(
    hull: &mut Option<BoundedConvexHull>,
    item: &Item,
    tops: &[Option<(ConvexPolygon, Plane)>],
    candidates: Option<&[usize]>,
) -> bool {
    let Some(boundary) = footprint_polygon(item) else {
        return false;
    };
    let h = match hull {
        Some(h) => {
            h.reset(boundary);
            h
        }
        None => hull.insert(BoundedConvexHull::new(boundary)),
    };
    let mut added = 0usize;
    let mut add = |top: &Option<(ConvexPolygon, Plane)>| {
        if let Some((poly, plane)) = top {
            if h.add_planar_polygon(poly, *plane) {
                added += 1;
            }
        }
    };
    match candidates {
        Some(c) => c.iter().for_each(|&i| add(&tops[i])),
        None => tops.iter().for_each(add),
    }
    added > 0
}

fn layout_seed(items: &[Item], config: &Config) -> Layout {
    // The broad phase: earlier items that can reach under each item, and
    // later items whose footprint bounds meet its own (for the centres of
    // mass). Supersets of what the exact tests keep, in ascending order, so
    // the points and weights come in the same order as without it.
    // Streamed from grids, one item at a time: memory O(N), where lists of
    // every pair took 1.5 GB for a 10 000-card stack.
    let index = config.spatial_index.then(|| {
        let reach: Vec<_> = items.iter().map(crate::spatial::reach_bounds).collect();
        let grid = Grid::new(&reach);
        (reach, grid)
    });
    let centers = if config.spatial_index {
        // Every later overlapping item, streamed from a grid.
        load_centers(items, config.seed_mass, usize::MAX)
    } else {
        seed_centers_of_mass(items, config.seed_mass)
    };
    let mut below: Vec<usize> = Vec::new();
    let mut results: Vec<ItemResult> = Vec::with_capacity(items.len());
    let mut tops: Vec<Option<(ConvexPolygon, Plane)>> = Vec::with_capacity(items.len());
    let mut hull: Option<BoundedConvexHull> = None;
    for (item_index, item) in items.iter().enumerate() {
        let c = centers[item_index];
        let candidates = match &index {
            Some((reach, grid)) => {
                below.clear();
                grid.earlier(reach, item_index, |i| {
                    below.push(i);
                    true
                });
                below.reverse();
                Some(below.as_slice())
            }
            None => None,
        };
        // Item 0, and items no earlier top face overlaps, lie flat.
        let result = if item_index > 0 && fill_seed_hull(&mut hull, item, &tops, candidates) {
            let search = hull.as_ref().map_or(TABLE_SEARCH, |h| h.find_support_plane(c));
            let pose = pose_on_plane(item.pose, item.bbox.min.y, search.support.plane());
            ItemResult { pose, center_of_mass: c, search: Some(search), contacts: Vec::new() }
        } else {
            ItemResult {
                pose: pose_on_table(item),
                center_of_mass: c,
                search: Some(TABLE_SEARCH),
                contacts: Vec::new(),
            }
        };
        tops.push(top_face(item, result.pose));
        results.push(result);
    }
    Layout {
        mode: Mode::Seed,
        items: results,
        report: None,
        past_friction: Vec::new(),
        unbalanced: Vec::new(),
        state: None,
    }
}

const TABLE_SEARCH: SupportSearch = SupportSearch { support: Support::Table, steps: 0, passes: 0, converged: true };

/// One believable layout's output: poses, contacts, report and state.
type Believable = (Vec<Pose3>, Vec<Vec<ContactForce>>, BelievableReport, PileState);

/// Mode `believable` on a pile of one cluster or more
/// ([`crate::clusters`]): each cluster laid out on its own
/// ([`lay_out_cluster`]) and the results put together in the pile's
/// indices; the pile is laid out whole where the poses of two clusters
/// come within [`CLUSTER_GAP_M`](crate::clusters::CLUSTER_GAP_M) of each
/// other (only a re-based box can take an item out of its reach). The
/// state returned records the configuration and each cluster's members
/// and report, for the clusters a later layout keeps.
fn lay_out_clusters(items: &[Item], config: &Config, previous: Option<&Layout>) -> (Believable, FrictionCertificate) {
    let start = previous.and_then(|p| p.state.as_ref());
    let found = if config.spatial_index { clusters(items) } else { clusters_brute_force(items) };
    let whole = |start| {
        let (mut out, cert) = lay_out_whole(items, config, start);
        out.3.kept = Some((*config, vec![((0..items.len()).collect(), out.2.clone())]));
        (out, cert)
    };
    if found.len() <= 1 {
        let Some(all) = found.iter().next() else { return whole(start) };
        let (mut out, cert, record) = lay_out_cluster(items, all, config, previous, start);
        out.3.kept = Some((*config, vec![(all.to_vec(), record)]));
        return (out, cert);
    }
    let parts = start.map(|s| s.split(items, found.iter()));
    let n = items.len();
    let mut cluster = vec![0usize; n];
    let mut poses = vec![Pose3::new(Vec3::ZERO, Quat::IDENTITY); n];
    let mut contacts = vec![Vec::new(); n];
    let mut report = BelievableReport::of_no_cluster();
    let mut cert = FrictionCertificate::listing_none(n);
    let mut states = Vec::with_capacity(found.len());
    let mut records = Vec::with_capacity(found.len());
    for (k, members) in found.iter().enumerate() {
        let part = parts.as_ref().map(|p| &p[k]);
        let ((p, c, r, s), pc, record) = lay_out_cluster(items, members, config, previous, part);
        for (local, &i) in members.iter().enumerate() {
            cluster[i] = k;
            poses[i] = p[local];
            cert.imbalance[i] = pc.imbalance[local];
        }
        for (local, forces) in c.into_iter().enumerate() {
            contacts[members[local]] =
                forces.into_iter().map(|f| ContactForce { below: f.below.map(|b| members[b]), ..f }).collect();
        }
        cert.past_friction.extend(pc.past_friction.iter().map(|&l| members[l]));
        cert.unbalanced.extend(pc.unbalanced.iter().map(|&l| members[l]));
        report.add_cluster(&r);
        records.push((members.to_vec(), record));
        states.push((members, s));
    }
    if !apart(items, &poses, &cluster) {
        return whole(start);
    }
    cert.past_friction.sort_unstable();
    cert.unbalanced.sort_unstable();
    let mut state = PileState::merged(items, states);
    state.kept = Some((*config, records));
    ((poses, contacts, report, state), cert)
}

/// Mode `believable` on the cluster `members` of `items` (all of them when
/// `items` is one cluster), in the cluster's own indices, from `part`, the
/// previous layout's state for it (in the same indices): as that layout
/// left it when it can be kept ([`kept_cluster`]); an item alone flat on
/// the table ([`layout_alone`], unless the state had re-based it onto
/// another face); any other cluster by [`lay_out_whole`]. Also returns the
/// report to record for the cluster in the state (a kept cluster's, the
/// one recorded when it was laid out).
fn lay_out_cluster(
    items: &[Item],
    members: &[usize],
    config: &Config,
    previous: Option<&Layout>,
    part: Option<&PileState>,
) -> (Believable, FrictionCertificate, BelievableReport) {
    let owned: Vec<Item>;
    let mine: &[Item] = if members.len() == items.len() {
        items
    } else {
        owned = members.iter().map(|&i| items[i].clone()).collect();
        &owned
    };
    let shared = part.map_or(0, |s| s.shared_prefix(mine));
    if let Some(kept) = previous.and_then(|p| kept_cluster(members, shared, config, p, part?)) {
        return kept;
    }
    let out = if members.len() == 1 && !(shared == 1 && part.is_some_and(|s| s.chart(0).is_some())) {
        let (pose, contacts, report, state) = layout_alone(&mine[0], shared == 1);
        ((vec![pose], vec![contacts], report, state), FrictionCertificate::listing_none(1))
    } else {
        lay_out_whole(mine, config, part)
    };
    let record = out.0 .2.clone();
    (out.0, out.1, record)
}

/// The cluster `members` (of the pile `previous` laid out; `shared` of
/// them, the first, in the prefix its state `part` for the cluster shares
/// with them) as `previous` left it, in the cluster's own indices, when
/// that layout had the same configuration and this same cluster, every
/// member shared: no new item reaches it, so its poses, forces and lists
/// stand as they were, bit for bit. Its report is the one recorded for it,
/// with no rounds or exchanges run and every item reused.
fn kept_cluster(
    members: &[usize],
    shared: usize,
    config: &Config,
    previous: &Layout,
    part: &PileState,
) -> Option<(Believable, FrictionCertificate, BelievableReport)> {
    let state = previous.state.as_ref()?;
    let (was, records) = state.kept.as_ref()?;
    if was != config || shared != members.len() || previous.items.len() != state.items().len() {
        return None;
    }
    let k = records.binary_search_by_key(&members.first(), |r| r.0.first()).ok()?;
    let (same, recorded) = &records[k];
    if same.as_slice() != members {
        return None;
    }
    let local = |i: usize| members.binary_search(&i).ok();
    let mut contacts = Vec::with_capacity(members.len());
    for &i in members {
        let forces: Option<Vec<ContactForce>> = previous.items[i]
            .contacts
            .iter()
            .map(|f| {
                Some(ContactForce {
                    below: match f.below {
                        Some(b) => Some(local(b)?),
                        None => None,
                    },
                    ..*f
                })
            })
            .collect();
        contacts.push(forces?);
    }
    let poses = members.iter().map(|&i| previous.items[i].pose).collect();
    let listed = |l: &[usize]| l.iter().filter_map(|&i| local(i)).collect::<Vec<_>>();
    let cert = FrictionCertificate {
        past_friction: listed(&previous.past_friction),
        unbalanced: listed(&previous.unbalanced),
        ..FrictionCertificate::listing_none(members.len())
    };
    let report =
        BelievableReport { iterations: 0, pivots: 0, restarted: false, reused: members.len(), ..recorded.clone() };
    let mut part = part.clone();
    part.kept = None;
    Some(((poses, contacts, report, part), cert, recorded.clone()))
}

/// Mode `believable` on the pile as one: the layout, its certificate, and
/// the layouts again that the certificate calls for ([`lay_out_again`]).
fn lay_out_whole(items: &[Item], config: &Config, start: Option<&PileState>) -> (Believable, FrictionCertificate) {
    let (poses, contacts, report, state) = layout_believable_from(items, config, start);
    let cert = certify(items, &poses, &contacts, config.friction);
    let (mut out, mut cert) = lay_out_again(items, config, (poses, contacts, report, state), cert);
    lay_tipped_boxes_flat(items, &mut out, &mut cert);
    (out, cert)
}

/// Each box the certificate still lists unbalanced that is tipped past
/// [`REBASE_MIN_TILT`](crate::rebase::REBASE_MIN_TILT), rests on the table
/// alone (its forces are the table's) and holds nothing up, laid flat on
/// the face it faces down with ([`BottomFace::tipped`]) where that face's
/// centre lies, when that pose keeps it clear of every other item by more
/// than the contact tolerance: it then stands alone on the table, as
/// [`layout_alone`] rests an item, and the state records the face.
///
/// Why: an item's bottom plane reaches 90° of tilt only at infinite slope,
/// so a die tipping over its edge onto its side creeps toward it and
/// stops a degree or two short, on the edge, its centre of mass past it
/// (the report's thick pile k = 5 of 100, seed 15 926 614 714: die 33,
/// 1.7° short, its centre 7.7 mm past the edge). A layout again re-bases
/// it (`lay_out_again`), but that layout is a whole one, kept only if it
/// lists fewer items in all, and there it was not.
fn lay_tipped_boxes_flat(items: &[Item], out: &mut Believable, cert: &mut FrictionCertificate) {
    let (poses, contacts, report, state) = out;
    let listed = cert.unbalanced.clone();
    for i in listed {
        if is_thin(&items[i]) || contacts[i].iter().any(|f| f.below.is_some()) {
            continue;
        }
        if contacts.iter().any(|c| c.iter().any(|f| f.below == Some(i))) {
            continue;
        }
        let Some(face) = BottomFace::tipped(poses[i]) else { continue };
        let Some((item, _)) = face.rebased(&items[i], poses[i]) else { continue };
        let (flat, forces, _, _) = layout_alone(&item, false);
        let mut pose = face.to_item_pose(flat);
        let mut b = Obb::new(&items[i], pose);
        // The turn back to the caller's item rounds its bottom corners to
        // within ~1e-17 m of the table, either side: lift it onto y = 0.
        let low = b.lowest();
        if low < 0.0 {
            pose.position.y -= low;
            b = Obb::new(&items[i], pose);
        }
        let bounds = b.aabb();
        let tol = CONTACT_TOLERANCE_M;
        let clear = items.iter().zip(poses.iter()).enumerate().filter(|&(j, _)| j != i).all(|(_, (it, &p))| {
            let o = Obb::new(it, p);
            bounds3_apart(&o.aabb(), &bounds, tol) || separation(&b, &o).0 > tol
        });
        if !clear {
            continue;
        }
        poses[i] = pose;
        contacts[i] = forces;
        *state = state.with_rebased(&[(i, face, item, [0.0; 3])]);
        report.rebased += 1;
        cert.unbalanced.retain(|&u| u != i);
        cert.imbalance[i] = 0.0;
    }
}

/// Lays the pile out once more, from the state the first layout left,
/// where its certificate lists items it could not rest and a second
/// layout can do better (`believable.rs`, module doc, A second layout):
///
/// * a box tipped past [`REBASE_MIN_TILT`](crate::rebase::REBASE_MIN_TILT)
///   that the certificate lists is re-based onto the face it faces down
///   with ([`crate::rebase`]);
/// * a pile with a thick item whose SLP ended at its round bound with items
///   listed unbalanced goes on from where it stopped (a pile of cards alone
///   is not: its listed items are the certificate's false alarms, fans of
///   200 listing 82 that all stand, and it has a second run of its own);
/// * in a pile with a thick item, every other item listed unbalanced is
///   dropped anew, in that layout or alone: it starts flat on the table
///   under the pile, as a new item does, with no rows held over for it or
///   for what rests on it (`PileState::with_dropped_again`), so the SLP
///   may find it another rest than the local optimum it stopped in (test
///   `items_left_unbalanced_rest_once_dropped_anew`).
///
/// A layout is kept when its certificate lists fewer items (unbalanced
/// first, then past friction) than the best so far, and the next one
/// starts from it, at most [`MAX_LAYOUTS_AGAIN`] in all.
fn lay_out_again(
    items: &[Item],
    config: &Config,
    first: Believable,
    cert: FrictionCertificate,
) -> (Believable, FrictionCertificate) {
    let (mut best, mut best_cert) = (first, cert);
    for _ in 0..MAX_LAYOUTS_AGAIN {
        let Some(next) = once_more(items, config, &best, &best_cert) else { break };
        let size = |c: &FrictionCertificate| (c.unbalanced.len(), c.past_friction.len());
        if size(&next.1) < size(&best_cert) {
            let (mut b, c) = next;
            b.2.iterations += best.2.iterations;
            b.2.pivots = b.2.pivots.saturating_add(best.2.pivots);
            b.2.reused = best.2.reused;
            best = b;
            best_cert = c;
        } else {
            break;
        }
    }
    (best, best_cert)
}

/// Layouts a believable [`layout_pile`] runs at most after the first where
/// the certificate lists items it could not rest (a tipped box to re-base,
/// or an SLP that ended at its round bound: `believable.rs`, module doc, A
/// second layout), each from the best so far while the last was better.
/// Session 29, items out with the reported ones held and items listed
/// unbalanced, summed over `messypile report --piles 42 --counts 52,100
/// --families thick --seed S` for S = 1, 1 000 and 5 000 (126 piles each):
///
/// | at most | thick 52 | thick 100 |
/// |---|---|---|
/// | 2 | 36, 38 listed | 109, 124 listed |
/// | 3 (this) | 32, 36 | 102, 116 |
/// | 4 | 30, 34 | 101, 114 |
///
/// Every seed gained or held. Thick 200 (the report's 34 piles): 83 → 80,
/// listed 99 → 94; mixed piles of 52 and 100 (the same three seeds) the
/// same. The third layout runs only after a second one that gained, and
/// is a whole layout again: the report's run over thick 100 at seed 1 000,
/// the other core idle, 74.3 s → 81.5 s (at most 4: 84.1 s); over thick 52,
/// 14.3 s → 15.8 s; over mixed 100 at seed 1, +9 % for no change in its
/// measures (its third layouts are tried and not kept). (A die that a
/// second layout re-based and that tipped on toward another face, thick
/// 100 k = 5 at seed 1, is re-based again in the third, but that layout
/// lists more items elsewhere and is not kept; `lay_tipped_boxes_flat`
/// lays it flat.)
/// When the bound was set (seed 1 alone, the engine of that day), at most
/// 1 → 2 → 3 gave thick 52 16, 16, 16 and thick 100 72 → 62 → 62.
pub const MAX_LAYOUTS_AGAIN: u32 = 3;

/// The next layout [`lay_out_again`] tries from `first`, and its
/// certificate: `None` when neither case applies.
fn once_more(
    items: &[Item],
    config: &Config,
    first: &Believable,
    cert: &FrictionCertificate,
) -> Option<(Believable, FrictionCertificate)> {
    let mut listed: Vec<usize> = cert.unbalanced.iter().chain(&cert.past_friction).copied().collect();
    listed.sort_unstable();
    listed.dedup();
    let changed: Vec<(usize, BottomFace, Item, [f64; 3])> = listed
        .into_iter()
        .filter(|&i| !is_thin(&items[i]))
        .filter_map(|i| {
            let face = BottomFace::tipped(first.0[i]).filter(|&f| first.3.chart(i) != Some(f))?;
            let (item, th) = face.rebased(&items[i], first.0[i])?;
            Some((i, face, item, th))
        })
        .collect();
    let go_on = !first.2.converged && !cert.unbalanced.is_empty() && !items.iter().all(is_thin);
    let again: Vec<usize> = if items.iter().all(is_thin) {
        Vec::new()
    } else {
        cert.unbalanced
            .iter()
            .copied()
            .filter(|&i| first.3.chart(i).is_none() && !changed.iter().any(|c| c.0 == i))
            .collect()
    };
    if changed.is_empty() && !go_on && again.is_empty() {
        return None;
    }
    let start = first.3.with_rebased(&changed).with_dropped_again(&again);
    let (poses, contacts, report, state) = layout_believable_from(items, config, Some(&start));
    let second = certify(items, &poses, &contacts, config.friction);
    Some(((poses, contacts, report, state), second))
}
