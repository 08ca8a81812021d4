//! Mode `believable` (DESIGN §3): the pile's rest pose as the least
//! potential energy subject to non-penetration, with every 2D pose fixed.
//!
//! Each item's pose is its bottom plane `y = a (x − x₀) + b (z − z₀) + e`
//! about its 2D position `(x₀, z₀)`, placed as the seed places an item on a
//! support plane ([`crate::layout::pose_on_plane`]). So three numbers
//! `θ = (a, b, e)` per item. The constraints come from the real geometry at
//! the current poses:
//!
//! * **table**: every bottom corner of every item at `y ≥ 0`;
//! * **pairs**: where a later item `j` overlaps an earlier item `i` in the
//!   table plane, `j`'s lower surface lies on or above `i`'s upper surface
//!   (unless one of them is thick and `j` lies under `i`, clear of it:
//!   below, Under an earlier item).
//!   The upper surface of a box is its up-facing faces (the top, and the
//!   sides a tilt turns up), the lower surface its down-facing faces; over
//!   each cell where one face of each overlaps, the gap is linear, so the
//!   condition holds exactly when it holds at the cell's corners;
//! * **side contacts**: where two boxes, one of them thick, are apart by
//!   less than [`SIDE_CONTACT_GAP_M`](crate::rows::SIDE_CONTACT_GAP_M) across a steep separating axis
//!   (closer to horizontal than [`SIDE_MAX_NORMAL_Y`](crate::rows::SIDE_MAX_NORMAL_Y)) that rises from the
//!   earlier item to the later, the later one's corners stay beyond the
//!   earlier one's along that axis, in place of the pair's rows (below,
//!   Side contacts);
//! * **bounds**: a trust region on each slope.
//!
//! Heights of tilted faces are nonlinear in `θ`; each row is linearised at
//! the current poses (central differences, step [`SLOPE_STEP`]; between
//! two faces as the gap of the contact's feature — a corner over a face, or
//! two edges crossing — whose material points move with the poses, where
//! the gap at a fixed table point is wrong to first order: `pair_linear`,
//! Rows between cards below) and the
//! linear program ([`crate::pile_lp`]) is solved again from the new poses
//! until they stop changing (sequential linear programming, at most
//! [`Config::max_iterations`](crate::Config) rounds; the layout reports
//! whether it converged). Starting from every item flat on the table, the
//! first round is the flat-footprint LP of DESIGN §3. The LP's multipliers
//! are the contact forces: at its optimum every item is in equilibrium for
//! the motions its three parameters allow. A row is a vertical gap at a
//! fixed table point, so its multiplier does the virtual work of a force
//! along the normal of the tilted face (δgap = n·δp / n_y): the optimum is
//! a frictionless equilibrium whose horizontal thrusts are taken by the
//! fixed 2D poses. Whether friction (μ) can take them is what
//! [`crate::equilibrium`] checks; on steep blocks it sometimes cannot.
//!
//! **The vertical-force polish.** A frictionless optimum is not yet a pile
//! that friction holds: its horizontal thrusts are taken by the fixed 2D
//! poses, and with the poses free only friction at the contacts can take
//! them, which moves where the normal forces must act. The moment of a
//! thrust about a tilted card is its force times the card's vertical arm
//! (up to the card's half-size times its slope, a few millimetres, not its
//! 0.3 mm thickness), and the LP puts its forces at the edges of their
//! contacts, so no margin is left: a 52-card fan came out with 51 cards
//! each 0.3 % out of balance (`imbalance` ≈ 0.003 > 1e-3), a 200-card fan
//! with 170 of 200 (seed 1). So once the frictionless SLP has converged
//! (or nearly: [`POLISH_START_STEP`]),
//! the rows between faces are linearised again as the vertical
//! displacement of the material point at each contact, on both of its
//! ends (central differences of the material point, not of the face's
//! height at a fixed table point): each multiplier is then a *vertical*
//! force, whose horizontal part is zero, so nothing is left for the 2D
//! poses to take and the LP's balance of vertical forces and torques is
//! the whole 3D balance (friction holds any vertical force on a face
//! tilted less than atan μ). A side contact's rows (below) keep their
//! force along the separating axis. This linearisation of the gaps is
//! exact only to first order in the slopes (it ignores the contact's
//! horizontal slip), so it is not used from the flat start: from there,
//! tall piles zig-zag (a 200-card fan did not converge in 24 rounds). And
//! a vertical-force equilibrium is not the frictionless minimum, so the
//! energy need not fall: polish rounds are accepted whenever their LP is
//! solved, start from trust regions of at most [`POLISH_TRUST_REGION`],
//! halve an item's region when its step runs into it and turns back
//! against the item's previous polish step (no merit can reject a
//! two-cycle), and end when the step moves no point by more than
//! [`POLISH_CONVERGED_MOTION_M`] (the base length); if that does not
//! happen by the layout's round bound (the sum of
//! [`Config::max_iterations`](crate::Config) and [`POLISH_ROUNDS`], so the
//! polish has [`POLISH_ROUNDS`] rounds and those the frictionless SLP left
//! unused), the frictionless optimum is returned. Measured with the
//! exact-cone check (believable layouts): fans of 52, seeds 0–41, 61 → 0
//! of 2 184 items out of equilibrium; fans of 100, seeds 0–9, 19 → 0 of
//! 1 000; fans of 200, six of the report's
//! seeds, 591 → 102 of 1 200 (26 of them reported past friction); deals of
//! 100 (seeds 0–9) 4 → 4, of 200 (seeds 0–5) 6 → 4; mixed piles of 52
//! (seeds 0–41) 25 → 25, of 100 (seeds 0–9) 14 → 11. Doubling the
//! regions instead (as the plane phase does) left 0 of the 200-card deals'
//! items out but 278 of the fans'; no rule measured was best on both.
//!
//! Until session 16 only rows between two thin items ([`THIN_ITEM_RATIO`])
//! were polished, and a row between a thin and a thick item kept the
//! normal force on both ends, so a tile or die on a card pushed the card
//! sideways. Polishing every item's rows, and, in a pile with a thick
//! item, giving up a polish that ends with more items held by a trust
//! bound than the frictionless optimum had (as one that does not settle
//! is given up), measured on the report's seeds (42 piles each, 34 at
//! 200; items out of equilibrium and not reported past friction, and in
//! brackets with the reported ones held,
//! [`crate::equilibrium::equilibrium_holding`]): mixed 52 1 → 0 (1 → 0),
//! mixed 100 98 → 54 (69 → 35), mixed 200 307 → 270 (233 → 199), thick
//! 10 13 → 9 (11 → 8), thick 52 217 → 218 (122 → 129), thick 100 749 →
//! 750 (497 → 496), thick 200 1 717 → 1 717. Without the second rule:
//! mixed 100 (31), thick 10 (11), thick 52 (131; one pile 1 → 11, its
//! polish ending with 13 items held). The thick family gains little
//! because most of its piles end held by a bound, and no polish starts
//! there (below; starting one anyway, thick 52 (129 → 200)). Piles of
//! cards alone lay out as before: on them the second rule reverted
//! polishes whose items were balanced (fans of 200, the report's 34:
//! items out of equilibrium 163 → 175, every one of the 12 reported past
//! friction; deals of 200 11 → 12).
//!
//! Until session 16, too, a polish step that ran into its trust region
//! halved it whichever way it went, so an item whose steps kept one
//! direction crept to a halt against its bound, held by it (the report's
//! mixed pile of 100, k = 32: a token's steps 3.1, 2.2, 0.8, 0.4 … mrad;
//! the polish ended with three items held and was given up, leaving 13
//! items out; now it ends with none held and is kept, and 12 are still
//! out, at μ = 5 as well: their polished forces are vertical, on faces
//! tilted 7°, at points the check lists as contact points, and balance
//! each of them to 1e-11, but a side contact in their pile, token 76 beside
//! card 77 across an axis of y 0.085, carries 12.8 of card 77's load by
//! pushing 151 sideways, a thrust the fixed 2D poses take and no friction
//! could, and the free check spreads that imbalance over the 12; with
//! token 76 held, 1 is out). Halving only a step that turns back (its
//! dot product with the item's last polish step < 0), measured with the
//! reported items held (the report's seeds): deals of 200 10 → 4 (items
//! held by a bound 13 → 4, SLP rounds 663 → 562), thick 52 129 → 120,
//! mixed 100 35 → 33, mixed 200 199 → 201, fans of 100 and 200 0 → 0
//! (fans of 200: rounds 1 136 → 1 243, exchanges 78 360 → 75 781), thick
//! 10 8 → 8, mixed 52 0 → 0.
//!
//! **The polish's tail.** Once its LPs make no exchange, the polish keeps
//! one active set, and the poses it seeks are the root of those rows'
//! gaps; but its rows have the gradients of vertical forces, not of the
//! gaps, so each round is a Newton step with another Jacobian, and the
//! steps shrink by a constant ratio (the report's fan of 200, k = 0: each
//! step −0.61 times the one before, cosine −0.998, over 22 rounds). Two
//! such steps along one direction (|cosine| ≥
//! [`POLISH_EXTRAPOLATION_MIN_COSINE`]) with the ratio ρ = δ₁·δ₂ / |δ₁|²
//! ([`POLISH_EXTRAPOLATION_RATIO`]) begin a geometric series whose sum is
//! δ₂ / (1 − ρ), and that step is taken instead (Aitken's Δ² on the
//! dominant mode); the next two rounds judge it. Measured: that fan 34 →
//! 19 rounds; over the report's 34 fans of 200, 1 190 → 1 141 rounds; the
//! counts of items out of equilibrium unchanged on every set measured
//! (fans of 100 and 200, deals of 200, mixed 52, 100 and 200, thick 10,
//! 52 and 100, the report's seeds).
//!
//! The SLP's merit (potential energy, and a penalty on exact penetration
//! where any is left; see Restoration below) also weighs overlaps that are
//! new at a candidate: pairs the LP had no rows for, whose later item the
//! step put under the earlier one (they do
//! not intersect, so the exact penetration does not see it; see
//! `new_overlap_penalty`); a candidate rejected for such overlaps alone
//! shrinks only the trust regions of the items in them. Measured, items out
//! of equilibrium: mixed 52, seeds 0–41, 25 → 15 of 2 184; thick 52, seeds
//! 0–29, 665 → 591 of 1 560; thick 100, seeds 0–5, 465 → 323 of 600; fans
//! and deals of 52 and 100 unchanged; but deals of 200 (the report's 34
//! seeds) 17 → 45 of 6 800 (112 when such a rejection shrank every trust
//! region, as any other does: one pile whose first steps made a new
//! overlap went 0 → 96 items out, crawling on with all its regions small).
//!
//! **Side contacts.** The pair rows say "the later item on or above the
//! earlier one over their shadows' overlap", and faces steeper than
//! [`FACE_MIN_NORMAL_Y`] have none. Two boxes side by side fit neither: a
//! die that leans its side face on another die's top edge had no row
//! there, so every LP step dropped it onto what lay below and restoration
//! lifted it back (the report's thick pile of 10, k = 3: three items out of
//! equilibrium), and a later die beside an earlier one on a slope, partly
//! under its overhang, was told to climb over it. Where the exact
//! separating axis of such a pair ([`crate::check::separation`]) is steep
//! and rises from the earlier item to the later, the rows are that
//! separation at the vertices of the pair's contact manifold: where the
//! later box's corners nearest along the axis ([`SIDE_CORNER_BAND_M`](crate::rows::SIDE_CORNER_BAND_M)) and
//! the earlier box's farthest meet, seen along it (`crate::manifold`),
//! each row the gap between the two boxes' material points over one
//! vertex, linearised in both items' θ; their multipliers are forces
//! along the axis, at the same place on both boxes. (Until session 25 the
//! rows paired every near corner of the one with every near corner of the
//! other: the force then pushed the two boxes at different corners, and a
//! die leaning its face on another box's top edge was held at its face's
//! four corners as if the edge were a wall: of the side forces on the
//! report's thick piles of 52, 104 of 114 acted more than 0.1 mm from the
//! box they pushed from, 51 more than 1 cm; now none acts more than 10 µm
//! from it. Measured, out of equilibrium with those reported past friction
//! held, the report's seeds: thick 10 2 → 1, thick 52 16 → 14, thick 100
//! 61 → 60, thick 200 87 → 88, mixed 100 8 → 8, mixed 200 18 → 26 (one
//! pile, k = 11, 9 → 15, the neighbours of a card listed unbalanced); with
//! `--seed 1000` thick 52 23 → 17, thick 100 67 → 44, mixed 100 4 → 1; with
//! `--seed 5000` 36 → 27, 73 → 47, 8 → 6. Rounds over the report's thick
//! piles of 52: 1 542 → 1 621.) An axis
//! that falls from the earlier item to the later cannot be kept by raising
//! the later one, and the LP's cold start (each item on its own rows, the
//! items below fixed where their own rows put them) then found no feasible
//! point for it. Measured (the exact-cone check, items out of equilibrium
//! and not reported past friction, the report's seeds, 42 piles each):
//! thick 10 10 → 12, thick 52 283 → 225 (out of equilibrium 534 → 486,
//! held by a bound 190 → 147), thick 100 938 → 881, thick 200 (34 piles)
//! 2 203 → 1 933, mixed 100 191 → 105, mixed 200 322 → 319, with axes
//! steeper than [`FACE_MIN_NORMAL_Y`] (0.2); with axes steeper than
//! [`SIDE_MAX_NORMAL_Y`](crate::rows::SIDE_MAX_NORMAL_Y) (0.5), as now: thick 52 217, thick 100 749, thick
//! 200 1 717, mixed 100 98, thick 10 13. With axes of either sense, thick
//! 52 711; only axes rising by more than 0.02, thick 52 249. Piles of
//! cards alone have no such rows.
//!
//! **Under an earlier item.** The pair rows put the later item on top, but
//! a later item can lie partly under an earlier one without touching it: a
//! token beside a tile tilted over it, a die under a card's raised edge.
//! Its rows then said "climb over it", violated by millimetres, so every
//! step that slid it there was rejected for the new overlap and the items
//! in it shrank their trust regions until their bounds held them (the
//! report's thick pile of 52, k = 1: 7 of its 26 rounds rejected so, 23
//! items held at the end; the thick pile of 200, k = 16: a tile on the
//! table whose LP put its weight on a card 227 mm above it, the climb being
//! the step every round rejected). Where one of the two is thick and their
//! exact separation ([`crate::check::separation`]) is apart, beyond
//! touching, across an axis that falls from the earlier item to the later,
//! the pair has no rows and the earlier item does not cover the later
//! one's shadow; should the step bring them into contact, restoration
//! (below) lifts the later one out, and the merit judges it. Measured on
//! the report's seeds (42 piles, 34 at 200), out of equilibrium with those
//! reported past friction held, before → after: thick 10 6 → 5, thick 52
//! 65 → 39, thick 100 169 → 101, thick 200 294 → 136, mixed 52 0 → 0,
//! mixed 100 9 → 8, mixed 200 23 → 18; piles converged: thick 52 18 → 32
//! of 42, thick 100 7 → 20, thick 200 1 → 9 of 34; items a bound holds at
//! the end, thick 52: 214 → 80. Variants on thick 52: axes falling by
//! more than 0.05, 0.2, 0.5 in y: 42, 49, 36; apart by more than 0, 0.1
//! mm, 1 mm: 37, 42, 39 (1 µm, this: 39). Two thin items keep their rows
//! (a pile of cards alone builds no boxes, Side contacts below); a card
//! under another card's raised edge was not measured.
//!
//! **Restoration.** Every candidate (of the frictionless SLP and of the
//! polish) is first lifted, item by item in placement order, straight up
//! by exactly what clears it of the table and the earlier items (the exact
//! pass's separating-axis interval, [`crate::check::overlap_interval`],
//! along +Y; only the height `e` changes, so the 2D pose stays). The
//! linearisation's error then shows as height, not as intersection: the
//! candidate is judged by its potential energy alone, against a current
//! state that is itself restored, and taken as restored, so every round
//! starts from a pile that intersects nothing (a feasible SLP). The penalty
//! merit it replaces weighed a micrometre of penetration like 0.1 mm of
//! height, so a long step whose tilted faces dipped into their neighbours
//! was rejected, every trust region shrank fourfold, and the items still
//! tipping ended held by their bounds. Measured (the exact-cone check,
//! items out of equilibrium and not reported past friction, on the
//! report's seeds), restoring the SLP's candidates: thick piles of 52 (42
//! piles) 550 → 421, items held by a bound 664 → 296, piles converged
//! 11 → 26; thick 100 (10 piles) 428 → 315; mixed 200 (6 piles) 97 → 63;
//! deals of 52 (42) 2 → 0, of 100 (10) 1 → 0; mixed 52 3 → 1; fans of 52,
//! 100 and 200 unchanged. Thick 52, seed 1: 26 → 12 rounds, 37 % fewer
//! instructions; deals, fans and scatters of 52 cost 2–7 % more
//! (callgrind). Restoring the polish's candidates too (it accepts every
//! solved round, so a polished state could keep an intersection for the
//! exact pass to lift: the report's thick pile k = 18 of 52, a die lifted
//! 7 mm and 18 items out, 5 with it): thick 52 421 → 408, fans of 200
//! 102 → 103. Not fixed (until session 21, where one of the two is
//! thick: Under an earlier item, above): a step that slides an item partly under an
//! earlier one without intersecting it (restoration only clears), whose
//! rows at the restored pose then demand it climb out, so no later
//! candidate lowers the energy (thick 52, k = 3: a die left 14 mm over the
//! die the LP says holds it, 38 items out). Lifting such items above too
//! was worse (thick 52 421 → 507: each costs a climb and rejects the
//! step); penalising their rows at the candidate by their height, 408 →
//! 391 at 52 but 315 → 341 on thick piles of 100 (neither kept).
//!
//! **Second-order correction.** A candidate whose restoration raised the
//! energy past the current state's (the step's linearisation let tilted
//! faces dip into their neighbours, and lifting them out cost more than
//! the step gained) is not rejected at once: the rows are built at the
//! unrestored candidate, one more LP from there (same trust regions, warm
//! from this round's active rows) corrects it, and the corrected point,
//! restored, is taken if it lowers the merit (the second-order correction
//! of Fletcher 1982, "Second order corrections for non-differentiable
//! optimization": the cure for steps that the linearisation of curved
//! constraints makes a merit function reject, the Maratos effect). Either
//! way every trust region shrinks fourfold, as for a rejection: the
//! linearisation was poor over them. Measured with the exact-cone check,
//! items out of equilibrium and not reported past friction, on the
//! report's seeds: deals of 200 (34 piles) 23 → 14 (k = 8: 26 rounds
//! unconverged and 7 out → 22 rounds, 1); fans of 200 (8 piles) 206 →
//! 157; mixed 200 (34) 355 → 322; thick 52 (42) 306 → 280; thick 100
//! (10) 256 → 222; mixed 100 (10) 53 → 53; the deals, fans and mixed
//! piles of 52 and 100 otherwise unchanged. Not kept: taking a corrected
//! point that does not raise the merit by more than the acceptance slack,
//! without shrinking (deals of 200 → 1, fans of 200 → 130, but mixed 200
//! → 587: corrected steps that gained nothing stalled the SLP into a
//! polish that two-cycled and handed back the frictionless optimum, k = 12
//! with 132 items out); taking only lowering ones without shrinking (deals
//! 5, mixed 200 420); halving a polish region below a step that turns back
//! on the last (damps those two-cycles, mixed 200 371, but every region so
//! shrunk holds its item: 220 cards of the deals of 200 reported
//! unsettled).
//!
//! **Held items.** A rejected candidate shrinks every trust region
//! fourfold, so an item still tipping can end a stall held by its slope
//! bounds, its region shrunk by other items' rejected steps: the SLP would
//! stop there (two rounds without a measurable gain) and report it
//! `unsettled`. At such a stop, the held items' regions go back to
//! [`INITIAL_TRUST_REGION`] and the rounds go on (within
//! [`Config::max_iterations`](crate::Config)). Measured as for
//! restoration above (with the restart below in place), items out of
//! equilibrium and not past friction: thick piles of 10 (42 piles) 14 → 10,
//! of 52 (42) 352 → 306; mixed piles of 200 (the report's 34) 406 → 355
//! (11 piles changed, 10 of them for the better); thick 100 (10 piles),
//! mixed 52 and 100, deals of 52 and 200, fans of 52 and 200 unchanged.
//!
//! **Held items at rest alone.** What a bound still holds when the SLP
//! ends is, most often, an item near the top of its pile, still tipping:
//! over the report's thick piles of 52 (42 piles, session 20), 57 of the
//! 85 items out of equilibrium (with those reported past friction held)
//! have no item on them, and nearly all of them one support. Each such
//! item that nothing later touches is then brought to rest alone, every
//! other item fixed (`rest_alone`): its own SLP, whose LP has three
//! variables and whose steps are judged by its own height, so no other
//! item's rejected step shrinks its trust region. Its rows and forces
//! replace its own in the state returned. (Not in a polished state, whose
//! forces are vertical; the loads it hands to the items below change, and
//! the friction certificate judges those.) The report's thick pile of 10,
//! k = 1: die 7, tilted 72°, held on card 2's edge, came to lean on tile 6
//! too, and the card of item 8, held, on die 7; 3 items out, now none
//! (die 7 past friction). Measured on the report's seeds (42 piles, 34 at
//! 200), items out of equilibrium with those reported past friction held,
//! before → after: thick 10 10 → 5, thick 52 85 → 68, thick 100 237 →
//! 183, thick 200 406 → 282, mixed 52 0 → 0, mixed 100 9 → 9, mixed 200
//! 25 → 25, deals of 200 2 → 2, fans of 200 0 → 0 (the card piles' held
//! cards stand either way). Without the drop onto what the candidate
//! meets: thick 10 4, thick 52 74, thick 100 185 (the lifted candidates
//! left items hanging, which the settling pass lowered, so more piles ran
//! twice: thick 100's rounds 1 611, against 1 133 with it); without it
//! and only where no later item's bounds overlap the item's (rather than
//! where none touches it): 7, 81, 227. A held item together with the
//! items on it, transitively (up to 8, the pile LP over them): thick 10
//! 5 → 7, thick 52 68 → 72, not kept. A candidate that slides under an
//! earlier item's overhang (a row between them violated, the two apart) is
//! rejected, and an item whose closing LP has no solution goes back to
//! where it started: until session 21 such an item kept the pile's forces
//! for a pose it had left (the report's thick pile of 52, k = 2: token 23's
//! whole weight on the nine of hearts, 2.1 mm away; 28 forces across gaps
//! over 10 µm in the report's 42 thick piles of 52, one of 50 mm; 1 after
//! this change, none with the rule of Open contacts, below).
//! Measured as above: thick 10 5 → 6, thick 52 68 → 65, thick 100 183 →
//! 169, mixed 100 9 → 9, mixed 200 25 → 23. What it does not fix: a die tipping
//! onto its side (its slopes grow without bound toward 90°, which a bottom
//! plane cannot reach: dice at 83–88° held on one edge), and held items
//! that carry others.
//!
//! **Restart.** What restoration does not fix leaves the SLP's state away
//! from the pile the exact passes return: an item the exact pass must lift,
//! or one hanging over what its LP said held it, which the settling pass
//! lowers (the report's thick pile k = 3 of 52: dice 14 mm over their
//! supports, settled by up to 51 mm, and 39 items out of equilibrium). Its
//! forces are then not the returned pile's. A layout whose exact passes
//! move an item by more than [`RESTART_TOLERANCE_M`] is run once more,
//! starting from its state restored and settled (every item where it rests,
//! as a previous layout's state would start it, without warm rows;
//! [`BelievableReport::restarted`]). Measured as above: thick piles of 52
//! (42 piles) 408 → 352, k = 3 39 → 6; thick 100 (10 piles) 315 → 256; no
//! pile of the deal, scatter, stack or fan families of 52 (seeds 1–3)
//! restarts, nor any pile of the determinism corpus.
//!
//! **Open contacts.** A force is returned only where its item touches what
//! it pushes from at the poses returned (the table, or an item within
//! [`crate::check::CONTACT_TOLERANCE_M`]); a row whose contact is open
//! there belongs to a step the SLP did not take, and its item is counted
//! with those the layout did not rest ([`BelievableReport::unsettled`]).
//! An SLP that ends unconverged can leave such rows: the report's thick
//! pile of 200, k = 16, left tile 192 on the table with its LP's whole
//! weight on a six of diamonds (item 187), 227 mm above it, the climb onto
//! that card being the step every round rejected (a later item under an
//! earlier one's overhang, which restoration does not fix, above). Over the report's
//! piles before this rule (session 21, a scratch harness), forces across
//! gaps over 10 µm: thick 52 1 of 6 229, thick 200 26 of 19 112 (and 101
//! before the rest alone's overhang test), mixed 200 2 of 20 301; none
//! between 1 and 10 µm, none on piles of cards.
//!
//! **A second layout.** Where the friction certificate
//! ([`crate::friction`]) lists items the layout could not rest, the layout
//! ([`crate::layout_pile`]) lays the pile out once more, from the state
//! this one left, in two cases, and keeps whichever layout's certificate
//! lists fewer items (and tries once more from it, at most
//! [`crate::layout::MAX_LAYOUTS_AGAIN`] layouts after the first):
//!
//! * *Tipped boxes.* An item's bottom plane reaches 90° of tilt only at
//!   infinite slope, so a die that tips over its edge stalls a degree or
//!   two short of lying on its side, on two contacts along the edge with
//!   its centre of mass past it (the report's thick piles of 52, session
//!   21: 9 of the 33 items the certificate listed unbalanced were dice at
//!   87.7–88.5°). A listed box tilted past
//!   [`crate::rebase::REBASE_MIN_TILT`] is re-based onto the face it faces
//!   down with ([`crate::rebase`], [`BelievableReport::rebased`]); the
//!   state remembers the face ([`PileState`]), so a layout from it rests
//!   the box on that face again.
//! * *The round bound.* A pile with a thick item whose SLP ended at
//!   [`Config::max_iterations`](crate::Config) with items listed
//!   unbalanced goes on from where it stopped (the report's thick pile of
//!   52, k = 33: a tower 130 mm high with 20 items held, 14 out; it
//!   converges in 40 more rounds with none). Not a pile of cards alone,
//!   whose listed items are mostly the certificate's false alarms (fans of
//!   200: 82 listed, all standing) and which has a second run of its own
//!   (Rows between cards, below).
//! * *Dropped anew* (session 28). In a pile with a thick item, every other
//!   listed unbalanced item starts the next layout flat on the table under
//!   the pile, as a new item does, with no rows held over for it or for
//!   what rests on it (`PileState::with_dropped_again`): the SLP is local,
//!   and one that stopped with items it could not rest may find them a
//!   rest from another start (thick 10, seed 466 352: items 1 and 2, test
//!   `items_left_unbalanced_rest_once_dropped_anew`; not a token left at
//!   35° against a die, thick 7 seed 745 366, whose pair has no rows and
//!   which comes back to the same pose). Measured
//!   (`messypile report --piles 42 --counts 52,100 --modes believable
//!   --families thick,mixed --seed S`, S = 1, 1 000, 5 000 summed; out with
//!   the reported ones held / listed unbalanced): thick 52 53 → 36 / 62 →
//!   38, thick 100 119 → 109 / 136 → 124, mixed 100 16 → 14 / 41 → 20,
//!   thick 10 and mixed 10 and 52 the same; the report's medians of thick
//!   52 +30–66 %, thick 100 +14–45 % (BENCHMARKS.md).
//!
//! Measured over the report's seeds (session 22, out with the reported
//! ones held): thick 10 5 → 2, thick 52 39 → 30 → 16 → 16 (re-basing,
//! then going on, then a second try), thick 100 101 → 74 → 72 → 62, thick
//! 200 136 → 104 → 104 → 103; mixed piles as before (18 at 200). The cost
//! is a layout more where one runs: thick piles of 100, median 2.1 ×
//! (BENCHMARKS.md); the second try added 7 % to their total and 36 % to the
//! thick 200 median.
//!
//! **Rows between cards.** In a pile of cards alone (every item thin,
//! [`THIN_ITEM_RATIO`]; since session 20 in every pile, below) a row of
//! the plane phase is the gap of the
//! contact's feature (`pair_linear`): a corner of one face over the other
//! face, or an edge of one crossing an edge of the other, whose material
//! points move with the poses. The gap at a fixed table point is exact
//! only while both faces are planes over that point; a card's far corner
//! moves sideways as the card tilts (its half-length times the sine of the
//! tilt), and the gap under a moving corner changes by the faces' relative
//! slope times that move, to first order in the step: the LP stepped
//! corners into their neighbours, restoration lifted them out, the merit
//! rose and the step was rejected (the report's fan of 100, k = 29: card
//! 58 lifted by 5e-4 × each step, 26 rounds with it held by a bound and no
//! polish, 42 cards out of equilibrium; with feature rows 9 rounds and
//! none). A feature's gap is only piecewise smooth: on a card seesawing on
//! an edge the feature switches between rounds, and the SLP can end with
//! an item held by its bound (fan of 100, k = 14: card 25 on card 24's
//! edge, 74 cards out; none with fixed-point rows). So a pile of cards
//! whose layout ends with an item held by a bound (its last LP solved) is
//! run once more with every row at fixed table points (`RowModel`), and
//! the run kept is the one whose polish was not reverted, then with fewer
//! items held, then converged (the first on a tie; ranked by items held
//! first, the fans of 200 below came out at 131: k = 7 kept a reverted
//! polish with 130 cards out over a run with one card held and 1 out).
//! Measured with the exact-cone check, items out of equilibrium and not
//! reported past friction on the report's seeds, fixed-point rows → with
//! features and the second run: fans of 100 (42 piles) 42 → 0, of 200 (8)
//! 157 → 2; deals of 200 (34) 14 → 11; rounds summed over those piles 414
//! → 367, 245 → 334, 439 → 708. The price is in the LP too: some fans'
//! LPs grow far harder (the report's fan of 200, k = 6: 2 588 → 48 565
//! exchanges over its rounds, 1.3 → 16 s: the rows at edge crossings —
//! with corner rows only, 2 537 exchanges and 1.2 s). Corner rows only
//! (crossings at fixed points) were measured and not kept: fans of 100 0,
//! of 200 (8 piles) 1, deals of 200 (34) 5, but over the report's 34 fans
//! of 200, 154 items out and not past friction against 4. Where two edges
//! cross at a small angle their crossing slides along them 1 / sin faster
//! than the edges move, so its row is exact over no useful step and badly
//! scaled; those keep the fixed point's row ([`CROSSING_MIN_SINE`](crate::faces::CROSSING_MIN_SINE), 0.05,
//! about 2.9°). Measured: the fan of 200 k = 6 48 565 → 933 exchanges
//! (16.4 → 0.57 s; but most of the 48 565 were cold starts after the LP's
//! walk back to feasibility failed, which `pile_lp` now repairs: with
//! those repairs and every crossing's row, 1 753); over the report's
//! seeds, items out and not past friction, fans
//! of 200 (34 piles) 4 → 4 (out in all 159 → 164), deals of 200 (34) 11 →
//! 10, fans of 100 (42) 0 → 0, and the report's median fan of 200 3.31 →
//! 2.39 s. With the bound at 0.02 those counts read 4, 11 and 0; at 0.15,
//! 8, 9 and 0. In piles with thick items too (tiles,
//! tokens, dice) feature rows between their cards helped the mixed family
//! and cost the thick one, and a second run there doubled the rounds: over
//! the report's seeds, feature rows alone: mixed 100 (42 piles) 191 → 167,
//! mixed 200 (34) 322 → 286, thick 52 (42) 280 → 305, thick 100 (the
//! report's 42 piles) 943 → 987, and a mixed pile of 52 (seed 2) ended at
//! the round bound with a token held; with a second run for every pile
//! with an item held, mixed 100 170, mixed 200 297, thick 52 275, thick
//! 100 (10 piles) 222 → 179, at about twice the rounds (mixed 200 887 →
//! 1 626, thick 52 1 312 → 2 444; the report's medians at 200: mixed 1.58
//! → 3.24 s, thick 3.48 → 6.17 s). Neither was kept, nor then feature
//! rows for every pair (thick items too: thick 52 348, thick 100 295).
//! Since session 20 every pile's first run has feature rows for every
//! pair, thick items' included (the second run stays for piles of cards
//! alone): with restoration, side contacts and the friction certificate in
//! place, the fixed point's first-order error is what stalls a thick pile.
//! The report's thick pile of 10, k = 22: a die tilted 8°, under a card
//! tilted 15°; the die's top edge moves sideways as it tips (16 mm × its
//! slope step), so where the LP raised the die 43 µm, restoration lifted
//! the card and the four items on it 32 µm each, every such step was
//! rejected, and trust regions of 10⁻⁶ ended with two dice held by their
//! bounds (3 items out; with feature rows 2). Measured on the report's
//! seeds (42 piles, 34 at 200; items out of equilibrium with those
//! reported past friction held), fixed points → feature rows: thick 10
//! 11 → 10, thick 52 95 → 85, thick 100 322 → 237, thick 200 523 → 406,
//! mixed 52 0 → 0, mixed 100 8 → 9, mixed 200 26 → 25. Items a bound holds
//! at the end: thick 52 97 → 248, thick 100 563 → 652 (more piles end with
//! one, fewer of their items out), mixed 200 121 → 69. Not kept: feature
//! rows in the polish (mixed piles of 52, seed 1, 7 → 40 rounds);
//! polishing a pile whose held items are frozen (fans of 100 74, thick 52
//! 320, deals of 200 19); starting the second run from the first's state
//! (as [`layout_believable_from`] would), not from scratch: as many
//! rounds, and fans of 200 25.
//!
//! An SLP that reaches its round bound unconverged takes two closing
//! rounds with tiny trust regions ([`CLOSING_ROUNDS`]), so the contacts of
//! the state it returns are the geometry's, not a long step's
//! linearisation. A final exact pass ([`crate::check`]'s separating-axis
//! test) lifts each item, in placement order, along its normal by exactly
//! what clears it ([`crate::check::overlap_interval`]), so no output ever
//! intersects.
//!
//! Rows are pruned: a pair whose whole overlap lies under a third item
//! placed between them is implied by that item's own rows. Connected
//! components of the overlap graph are solved as separate LPs.
//!
//! **A pile that grew** ([`layout_believable_from`], [`PileState`]): a
//! layout leaves each item's θ and the rows that held it up; the next
//! layout of the same pile starts its first items there (the longest
//! prefix the two piles share) and its round 0 from those rows, with the
//! new items placed on top as the cold start places them
//! ([`crate::pile_lp::solve_pile_from`] takes such a partial start). The
//! LP then only has to carry the new load: a 200-card deal's first round
//! needs a few dozen exchanges where the cold start needs thousands
//! (BENCHMARKS.md has the times). From a state that shares no item the
//! layout is the one from scratch, bit for bit.

use crate::check::{separation, Obb};
use crate::faces::{com_linear, face_corners, face_plane, pose_of, BOTTOM_FACE, TOP_FACE};
use crate::geom::{Plane, Pose3, Vec3};
use crate::groups::Groups;
use crate::item::Item;
use crate::layout::Config;
use crate::mass::SeedMassParams;
use crate::pile_lp::{row_starts, solve_pile_with, Budget, PileRow};
use crate::polygon::ConvexPolygon;
use crate::rebase::BottomFace;
use crate::rows::{build_rows, build_rows_of, components, nearest_in, side_force_point, RowKind};
use crate::settle::{clearing_step, lift_clear, overlap_xz, settle_down, LIFT_ROUNDS, SETTLE_TOLERANCE_M};
use crate::spatial::bounds3_apart;

/// Items no thicker than this fraction of their smaller horizontal size
/// are thin (dimensionless): cards. A poker card is 0.005, a token 0.12, a
/// tile 0.2, a die 1. Only a pile of thin items alone gets rows that
/// follow the contact's feature (module doc, Rows between cards), only two
/// thin items get rows over an edge's strip, only a thin item's cold start
/// foresees its loads, and only a pair with a thick item can have a side
/// contact: a card's side faces are 0.3 mm tall. (Until session 16 the
/// vertical-force polish, too, linearised only thin items' rows.)
pub const THIN_ITEM_RATIO: f64 = 0.05;

pub(crate) fn is_thin(item: &Item) -> bool {
    let size = item.bbox.size();
    size.y <= THIN_ITEM_RATIO * size.x.min(size.z)
}

/// Step of the central differences on the slopes (dimensionless): the
/// truncation error is O(step²) ≈ 1e-12 relative, the rounding error
/// O(ε / step) ≈ 1e-10 relative.
pub const SLOPE_STEP: f64 = 1e-6;

/// A face whose normal is closer to horizontal than this (|n_y|, the
/// cosine of its angle to the vertical; 0.2 is 78° from vertical) is left
/// out of the linearisation:
/// its height over the table is ill-conditioned, and so near-vertical a face
/// cannot carry an item above it unless the two are tilted by ~90° together.
/// The exact final pass still separates anything it would have held apart.
pub const FACE_MIN_NORMAL_Y: f64 = 0.2;

/// The SLP stops when no slope changes by more than this (radians, about)
/// and no height by more than this many metres in a round: 0.1 µm, a tenth
/// of the base length (the exact final pass removes what is left).
pub const CONVERGED_STEP: f64 = 1e-7;

/// The vertical-force polish stops when its step moves no point of any
/// item by more than this (metres; bounded above by the step's height
/// change plus the item's reach times its slope changes): the base length,
/// [`crate::tolerance::LINEAR_SLOP_M`], what "touching" means. Its steps
/// shrink only linearly (module doc, The polish's tail), and the last ones
/// before [`CONVERGED_STEP`] moved nothing anyone can see. Measured against
/// [`CONVERGED_STEP`] (`messypile report`, 42 piles × counts 2–100 and 34 at
/// 200): items out of equilibrium not reported past friction, and with the
/// reported ones held, unchanged on every row (fans of 200 2 and 0, deals of
/// 200 4 and 4, mixed 100 49 and 33, thick 52 209 and 120, …); all items
/// out, fans of 200 171 → 160, the rest unchanged; tilt percentiles
/// unchanged but fans of 200 p50 14.58° → 14.65°; on the rows whose
/// largest drop read 1e-9 µm, up to 0.034 µm (fans of 200). Fans of 200
/// (the report's seeds, `examples/probe`, the two engines side by side):
/// 1 243 → 1 068 SLP rounds, exchanges 75 781 → 78 561, summed layout
/// time 53.6 → 50.6 s; deals of 200 562 → 541 rounds.
pub const POLISH_CONVERGED_MOTION_M: f64 = crate::tolerance::LINEAR_SLOP_M;

/// The most a step `delta` moves any point of any item, metres, bounded
/// above to first order: a bottom-plane step `(δa, δb, δe)` lifts the item
/// by `δe` and turns it by at most `|δa| + |δb|` radians (the slopes are
/// tangents), so a point at distance `r` from the item's origin moves by
/// at most `|δe| + r (|δa| + |δb|)`; no box point is further than the
/// box's half-diagonal plus its centre's distance.
fn step_motion(items: &[Item], delta: &[Theta]) -> f64 {
    items.iter().zip(delta).fold(0.0f64, |m, (it, d)| {
        let reach = 0.5 * it.bbox.size().length() + it.bbox.center().length();
        m.max(d[2].abs() + reach * (d[0].abs() + d[1].abs()))
    })
}

/// Largest trust region on each slope (dimensionless, ≈ rad).
pub const MAX_TRUST_REGION: f64 = 0.6;

/// Initial trust region on each slope (dimensionless, ≈ rad). Small: the
/// flat LP of the first round is blind to the cost of tilting (to first
/// order a card tilting about its centre of mass does not raise it), so a
/// large first step picks steep tilts at random; later rounds see the real
/// cost and widen the region where steps run into it.
pub const INITIAL_TRUST_REGION: f64 = 0.1;

/// Pivot budget of one LP solve, per item.
pub const PIVOTS_PER_ITEM: u32 = 200;

/// An item's height may rise by at most this many times its diagonal in one
/// round (dimensionless).
pub const HEIGHT_STEP_SIZES: f64 = 2.0;

/// A force the solver found between an item and what holds it up.
///
/// Guarantee: the item touches what the force pushes from at the poses
/// returned (the table, or `below` within
/// [`crate::check::CONTACT_TOLERANCE_M`]; module doc, Open contacts).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactForce {
    /// The item below (`None`: the table).
    pub below: Option<usize>,
    /// Where, in world space.
    pub point: Vec3,
    /// The vertical component of the contact's force, in units of g times
    /// the unit of [`Item::mass`] (a force of 1 holds up an item of mass 1,
    /// whatever the item this contact belongs to; loads from above
    /// included): the LP multiplier of the vertical gap at `point`. In a
    /// polished pile (module doc) the force is vertical, except at a side
    /// contact; otherwise it acts along the normal of the face below
    /// (at a side contact, module doc, along the two boxes' separating
    /// axis, `point` then the item's point at a vertex of the two boxes'
    /// contact manifold) and its horizontal part
    /// is held by the item's fixed 2D pose.
    pub force: f64,
    /// The unit direction the force pushes the item in (see `force`): +Y,
    /// the normal of the face below, or the side contact's axis. The force
    /// itself is `direction × force / direction.y`.
    pub direction: Vec3,
}

/// Diagnostics of a believable layout.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BelievableReport {
    /// SLP rounds run (over both runs when the layout ran twice: module
    /// doc, Rows between cards, and Restart). A pile of several clusters
    /// ([`crate::clusters`]) lays each out apart: this is then the most
    /// rounds any of them ran; `converged` and `optimal` hold for all of
    /// them, `restarted` for any, `max_lift` and `max_settle` are the
    /// largest, and the counts are sums.
    pub iterations: u32,
    /// Whether the poses stopped changing within the bound.
    pub converged: bool,
    /// LP exchanges over all rounds.
    pub pivots: u32,
    /// Whether the LP of the round whose state is returned reached its
    /// optimum (every force ≥ 0): the contact forces are then a static
    /// equilibrium.
    pub optimal: bool,
    /// The largest lift the exact pass applied, metres.
    pub max_lift: f64,
    /// Rows in the last round's LP (after pruning).
    pub rows: usize,
    /// The largest distance the settling pass lowered an item that the
    /// linearisation had left hanging, metres (0 for a converged pile).
    pub max_settle: f64,
    /// Items that the returned round's LP held up partly by a trust-region
    /// bound on their slopes rather than by contacts (a bound's multiplier
    /// above 10⁻⁹ of the item's weight; for an item brought to rest alone,
    /// module doc, Held items at rest alone, its own last LP), or by a
    /// contact that is open at the poses returned (module doc, Open
    /// contacts): the SLP stopped before they came to rest, so they are
    /// not in static equilibrium even in its model (0 when every item is
    /// held by contacts alone).
    pub unsettled: u32,
    /// Whether the layout was run once more from where the exact passes
    /// left its first SLP (a lift or a settle past
    /// [`RESTART_TOLERANCE_M`]; module doc, Restart). `iterations` and
    /// `pivots` count both runs; the other fields describe the second.
    pub restarted: bool,
    /// Items whose poses and supports were taken from a previous layout of
    /// the same pile ([`layout_believable_from`]; 0 from scratch).
    pub reused: usize,
    /// Boxes laid out resting on another of their faces because they had
    /// tipped over ([`crate::rebase`]): [`layout_pile`](crate::layout_pile)
    /// decides which, and [`layout_believable_from`] counts those its start
    /// state re-based. 0 when none, or when the pile laid out so was not
    /// the better one.
    pub rebased: u32,
}

impl BelievableReport {
    /// The report of a pile laid out cluster by cluster
    /// ([`crate::clusters`]), before any cluster is added: converged and
    /// optimal, zero elsewhere.
    #[must_use]
    pub(crate) fn of_no_cluster() -> Self {
        Self { converged: true, optimal: true, ..Self::default() }
    }

    /// Adds one cluster's report: the rounds of the slowest cluster (the
    /// clusters run their rounds apart), whether all converged and ended
    /// optimal and whether any restarted, the largest lift and settle, and
    /// the sums of the rest.
    pub(crate) fn add_cluster(&mut self, part: &Self) {
        self.iterations = self.iterations.max(part.iterations);
        self.converged &= part.converged;
        self.pivots = self.pivots.saturating_add(part.pivots);
        self.optimal &= part.optimal;
        self.max_lift = self.max_lift.max(part.max_lift);
        self.rows += part.rows;
        self.max_settle = self.max_settle.max(part.max_settle);
        self.unsettled = self.unsettled.saturating_add(part.unsettled);
        self.restarted |= part.restarted;
        self.reused += part.reused;
        self.rebased = self.rebased.saturating_add(part.rebased);
    }
}

/// What a believable layout leaves for the next layout of the same pile:
/// each item's bottom plane θ and the LP rows that hold it up (by what they
/// stand for: the table corner, or the item below, faces and point) — of
/// the frictionless optimum when the layout went on to polish it (module
/// doc), since the next layout starts with the frictionless phase.
///
/// [`layout_believable_from`] starts from it for the items the two piles
/// share (the longest common prefix: same id, 2D pose, box and mass) and
/// places the rest as the cold start does, each on what lies below it. A
/// card dropped on a laid-out pile then costs a few warm rounds instead of
/// a layout from scratch, and the cards already down move only as much as
/// the new load moves them (measured in BENCHMARKS.md). The result is
/// deterministic given the state, but it is not bit-identical to a layout
/// of the whole pile from scratch: the SLP takes another path to a rest
/// pose of the same model (both are checked by the same measures).
#[derive(Clone, Debug, PartialEq)]
pub struct PileState {
    items: Vec<Item>,
    /// The items laid out resting on another face ([`crate::rebase`]), by
    /// index, with the face and the re-based copy that `th` and `active`
    /// describe; in index order.
    rebased: Vec<(usize, BottomFace, Item)>,
    th: Vec<Theta>,
    /// The returned round's active rows: what each stands for and its item.
    active: Vec<(RowKind, usize)>,
    /// The layout's configuration and its clusters ([`crate::clusters`]):
    /// each cluster's members and report (set by
    /// [`layout_pile_from`](crate::layout_pile_from); `None` in the part of
    /// a state one cluster's layout starts from). A later layout with the
    /// same configuration keeps a cluster that its items still form,
    /// unchanged, as it was.
    pub(crate) kept: Option<(Config, Vec<ClusterRecord>)>,
    /// Per item, what a cold start of its component was measured to cost
    /// (`ColdStart::cost`, exchanges per item times their factor; `None`
    /// before one had). A layout from this state budgets its warm walks by
    /// it: without a measure a walk is unbounded, and a card dropped on a
    /// stack of 200 walked 187 exchanges where the cold start takes 33.
    cold: Vec<Option<f64>>,
}

/// One cluster of a layout, as its state records it: its members
/// (ascending) and its report.
pub(crate) type ClusterRecord = (Vec<usize>, BelievableReport);

impl PileState {
    /// The items it was computed for, in placement order.
    #[must_use]
    pub fn items(&self) -> &[Item] {
        &self.items
    }

    /// How many of `items` it can start (its longest common prefix with them).
    #[must_use]
    pub fn shared_prefix(&self, items: &[Item]) -> usize {
        self.items.iter().zip(items).take_while(|(a, b)| a == b).count()
    }

    /// The face item `i` was laid out resting on, when not its bottom.
    #[must_use]
    pub(crate) fn chart(&self, i: usize) -> Option<BottomFace> {
        self.rebased.iter().find(|c| c.0 == i).map(|c| c.1)
    }

    /// This state with the items `changed` names (by index) re-based onto
    /// the given faces, as the given copies at the given bottom planes
    /// `(a, b, e)` ([`crate::rebase`]). The rows it keeps are the other
    /// items': a re-based item's corners and faces are another box's.
    #[must_use]
    pub(crate) fn with_rebased(&self, changed: &[(usize, BottomFace, Item, Theta)]) -> Self {
        let mut s = self.clone();
        for (i, face, item, th) in changed {
            s.rebased.retain(|c| c.0 != *i);
            s.rebased.push((*i, *face, item.clone()));
            s.th[*i] = *th;
        }
        s.rebased.sort_by_key(|c| c.0);
        s.forget(|i| changed.iter().any(|c| c.0 == i));
        s
    }

    /// This state with the items `again` dropped anew: flat on the table
    /// under the pile, as a new item starts, with no rows held over for
    /// them or for the items on them.
    #[must_use]
    pub(crate) fn with_dropped_again(&self, again: &[usize]) -> Self {
        let mut s = self.clone();
        for &i in again {
            s.th[i] = [0.0; 3];
        }
        s.forget(|i| again.contains(&i));
        s
    }

    /// Forgets, for a second layout from this state, its cold-start
    /// measures and the rows held over for the items `changed` picks and
    /// for those on them.
    fn forget(&mut self, changed: impl Fn(usize) -> bool) {
        // A second layout measures its own cold starts (as before session
        // 25: the first layout's measures would change its walks).
        self.cold.iter_mut().for_each(|c| *c = None);
        self.active.retain(|&(kind, up)| {
            !changed(up)
                && match kind {
                    RowKind::Pair { below, .. } | RowKind::Side { below, .. } => !changed(below),
                    RowKind::Table(_) | RowKind::Bound(_) => true,
                }
        });
    }

    /// The state of `items` at the planes `th`, none re-based, with no
    /// rows held over (a next layout starts their LP cold).
    fn without_rows(items: Vec<Item>, th: Vec<Theta>) -> Self {
        let cold = vec![None; items.len()];
        Self { items, rebased: Vec::new(), th, active: Vec::new(), kept: None, cold }
    }

    /// The parts of this state the layouts of `items`' clusters start
    /// from (`clusters`: each cluster's members, ascending indices into
    /// `items`), each in its cluster's own indices: the shared items among
    /// its members (those of the longest common prefix with `items`, a
    /// prefix of the members) and the rows between them. A row joining
    /// two clusters is dropped (none can exist: [`crate::clusters`]). One
    /// pass over the state, whatever the number of clusters.
    #[must_use]
    pub(crate) fn split<'a>(&self, items: &[Item], clusters: impl Iterator<Item = &'a [usize]>) -> Vec<Self> {
        let reused = self.shared_prefix(items);
        // Each shared item's cluster and index in it.
        let mut at = vec![(usize::MAX, 0usize); reused];
        let mut parts = Vec::new();
        for (k, members) in clusters.enumerate() {
            let mut part = Self::without_rows(Vec::new(), Vec::new());
            for (local, &i) in members.iter().take_while(|&&i| i < reused).enumerate() {
                at[i] = (k, local);
                part.items.push(self.items[i].clone());
                part.th.push(self.th[i]);
                part.cold.push(self.cold.get(i).copied().flatten());
            }
            parts.push(part);
        }
        let place = |i: usize| at.get(i).copied().filter(|&(k, _)| k != usize::MAX);
        for (i, face, item) in &self.rebased {
            if let Some((k, local)) = place(*i) {
                parts[k].rebased.push((local, *face, item.clone()));
            }
        }
        for &(kind, up) in &self.active {
            let Some((k, local)) = place(up) else { continue };
            let below = kind.with_below(|b| place(b).filter(|&(kb, _)| kb == k).map(|(_, l)| l));
            if let Some(kind) = below {
                parts[k].active.push((kind, local));
            }
        }
        parts
    }

    /// The state of a pile laid out cluster by cluster: `parts` pairs each
    /// cluster's members (indices into `items`) with its layout's state.
    #[must_use]
    pub(crate) fn merged(items: &[Item], parts: Vec<(&[usize], Self)>) -> Self {
        let mut s = Self::without_rows(items.to_vec(), vec![[0.0; 3]; items.len()]);
        for (members, part) in parts {
            for (k, th) in part.th.iter().enumerate() {
                s.th[members[k]] = *th;
            }
            for (k, c) in part.cold.iter().enumerate() {
                s.cold[members[k]] = *c;
            }
            s.rebased.extend(part.rebased.into_iter().map(|(k, face, item)| (members[k], face, item)));
            let global = |k: usize| members.get(k).copied();
            s.active.extend(part.active.iter().filter_map(|&(kind, up)| Some((kind.with_below(global)?, global(up)?))));
        }
        s.rebased.sort_by_key(|c| c.0);
        s
    }

    /// This state as one run of the SLP sees it: the re-based items in
    /// their copies' place.
    fn as_run(&self) -> Self {
        let mut s = self.clone();
        for (i, _, item) in std::mem::take(&mut s.rebased) {
            if let Some(slot) = s.items.get_mut(i) {
                *slot = item;
            }
        }
        s
    }
}

/// The parameters θ = (a, b, e) of one item.
pub(crate) type Theta = [f64; 3];

/// A previous round's contact row is found again at the nearest corner of
/// the same face pair within this distance, metres.
const MATCH_DISTANCE_M: f64 = 0.01;

/// An item whose last solved round moved its slopes by less than this
/// (dimensionless; 0.06°, [`WALK_FLAT_OPTIMUM_SLOPE`]) has come to rest:
/// a contact row it lost between rounds gets a closed contact row as its
/// stand-in in the warm start, not a bound (`map_active`). Measured
/// (`examples/probe`, exchanges summed over `Family::generate(N, 1..)`),
/// without the stand-in → with it at 1e-4, 1e-3 (this) and 1e-2: stacks
/// of 52 (12 seeds) 332 → 202, 202, 202, of 200 (4) 64 → 19, 19, 19, of
/// 1 000 (2) 181 → 141; mixed piles of 200 (3) 40 262 → 40 262, 27 348,
/// 27 348 (6.29 → 3.57 s); thick 52 (6) 12 782 → 11 514 at 1e-3; deals of
/// 200 (4) 2 757 → 2 757, 2 757, 2 843 (for every item: 3 356, since a
/// deal's round 0 moves its cards far, and what held them before is no
/// longer what holds them); deals, fans and mixed piles of 52, fans of
/// 200, within 1 %. A stack of 3 000 gains nothing (521 → 587): its warm
/// starts fail on bases that are not block-triangular. Over the report's
/// piles (`messypile report` seeds; a scratch harness): mixed 200 (34
/// piles) 309 417 → 283 570 exchanges, 967 → 848 rounds; deals of 200
/// (34) 32 780 → 32 629; thick 52 (42) 91 498 → 91 668; mixed 100 (42)
/// 84 978 → 84 677; fans of 200 (12) the same.
pub const STILL_SLOPE: f64 = WALK_FLAT_OPTIMUM_SLOPE;

/// The rows of this round that stand for the previous round's active rows
/// (same item, same kind and faces, nearest point within [`MATCH_DISTANCE_M`];
/// else the item's nearest free row within it; else, for an item that had
/// come to rest (`still`, [`STILL_SLOPE`]), a closed contact row of it;
/// else one of its free bound rows), or `None` when any cannot be found.
fn map_active(
    prev: &[RowKind],
    prev_up: &[usize],
    (rows, kinds, still): (&[PileRow], &[RowKind], &[bool]),
    start: &[usize],
) -> Option<Vec<usize>> {
    let mut out = Vec::with_capacity(prev.len());
    let mut taken = vec![false; kinds.len()];
    for (k, &up) in prev.iter().zip(prev_up) {
        let (lo, hi) = (start[up], start[up + 1]);
        let found = match *k {
            RowKind::Table(c) => (lo..lo + 4).find(|&id| matches!(kinds[id], RowKind::Table(cc) if cc == c)),
            RowKind::Bound(b) => (lo + 4..lo + 9).find(|&id| matches!(kinds[id], RowKind::Bound(bb) if bb == b)),
            // The nearest free manifold vertex of the same pair (its
            // vertices move with the poses, as a pair row's points do).
            RowKind::Side { below, point, .. } => {
                let mut best: Option<(usize, f64)> = None;
                for id in lo..hi {
                    if let RowKind::Side { below: b, point: p, .. } = kinds[id] {
                        let d = (p - point).length_squared();
                        if b == below
                            && !taken[id]
                            && d < MATCH_DISTANCE_M * MATCH_DISTANCE_M
                            && best.is_none_or(|(_, bd)| d < bd)
                        {
                            best = Some((id, d));
                        }
                    }
                }
                best.map(|(id, _)| id)
            }
            RowKind::Pair { below, point, faces } => {
                // The nearest row of the same lower item and faces; failing
                // that (the face pair or the lower item can change between
                // rounds: a tilt turns a side face up, another item now
                // covers the point) the item's nearest row that is not
                // taken. Both within the distance, in one pass. The LP
                // checks the warm point and walks back to feasibility from
                // it if it must (measured: a 200-card deal 7 075 → 5 300
                // exchanges, thick 52 2 691 → 2 145). For an item at rest
                // (`still`), neither one taken: two of its rows near one
                // new row made a warm set with a row twice, singular,
                // repaired at a cost (a stack of 3 000 cards, its start
                // refined by `pile_lp`: 1.06 G of its 2.74 G instructions in
                // that warm start). For the others as before: the repair
                // then picks the row the basis lacks. (Measured, the
                // report's thick piles of 200, 34 piles, out with the
                // reported held: 80 as before; no row taken twice for any
                // item, 129; the nearest untaken exact row first, then a
                // taken one, then any, 89, the stack still repaired;
                // this, 98, and 1 623 → 1 595 out in all.)
                let mut exact: Option<(usize, f64)> = None;
                let mut exact_free: Option<(usize, f64)> = None;
                let mut near: Option<(usize, f64)> = None;
                for id in lo..hi {
                    if let RowKind::Pair { below: b, point: p, faces: f } = kinds[id] {
                        let d = (p - point).length_squared();
                        if d >= MATCH_DISTANCE_M * MATCH_DISTANCE_M {
                            continue;
                        }
                        if b == below && f == faces && exact.is_none_or(|(_, bd)| d < bd) {
                            exact = Some((id, d));
                        }
                        if b == below && f == faces && !taken[id] && exact_free.is_none_or(|(_, bd)| d < bd) {
                            exact_free = Some((id, d));
                        }
                        if !taken[id] && near.is_none_or(|(_, bd)| d < bd) {
                            near = Some((id, d));
                        }
                    }
                }
                if still.get(up).copied().unwrap_or(false) {
                    exact_free.or(near).map(|(id, _)| id)
                } else {
                    exact.or(near).map(|(id, _)| id)
                }
            }
        };
        // Lost (the pair no longer overlaps, the point moved away): one of
        // the item's slope and height bounds stands in, if one is free, so
        // the round still starts warm (the LP walks back from there).
        // (Measured with the load-aware cold start, piles of 200, seeds
        // 0–3: a fan lost a row after round 0 and its rounds 1–3 started
        // cold, 7 279 exchanges in one of them, where the stand-in left 92;
        // thick piles 16.7 → 12.9 s with it alone.)
        // Lost from an item that had come to rest (its last step's slopes
        // below `STILL_SLOPE`): a contact row of it that is closed here
        // stands in, the nearest to a lost pair row's point (else the most
        // nearly closed), so the warm point stays where the item rests (a
        // bound pins a slope at its trust region: a 3 000-card stack's
        // card 26 tilted by 0.1 with the 2 974 cards above it, and the walk
        // back ran out of its budget).
        let closed = |id: usize| {
            !taken[id] && !matches!(kinds[id], RowKind::Bound(_)) && -rows[id].rhs <= crate::pile_lp::CLOSED_SLACK_M
        };
        let nearest = |score: &dyn Fn(usize) -> f64, keep: &dyn Fn(usize) -> bool| {
            (lo..hi).filter(|&id| closed(id) && keep(id)).fold(None, |best: Option<usize>, id| match best {
                Some(b) if score(b) <= score(id) => Some(b),
                _ => Some(id),
            })
        };
        let found = found.or_else(|| {
            if !still.get(up).copied().unwrap_or(false) {
                return None;
            }
            let gap = |id: usize| -rows[id].rhs;
            let to_pair = match *k {
                RowKind::Pair { point: v, .. } => nearest(
                    &|id| match kinds[id] {
                        RowKind::Pair { point, .. } => (point - v).length_squared(),
                        _ => f64::INFINITY,
                    },
                    &|id| matches!(kinds[id], RowKind::Pair { .. }),
                ),
                _ => None,
            };
            to_pair.or_else(|| nearest(&gap, &|_| true))
        });
        let found = found.or_else(|| {
            [0usize, 2, 4, 1, 3]
                .into_iter()
                .map(|b| lo + 4 + b)
                .find(|&id| id < hi && !taken[id] && matches!(kinds[id], RowKind::Bound(_)))
        });
        let id = found?;
        taken[id] = true;
        out.push(id);
    }
    Some(out)
}

/// The result of one LP round: increments, forces, statistics.
struct Round {
    delta: Vec<Theta>,
    forces: Vec<(usize, f64)>,
    pivots: u32,
    optimal: bool,
}

/// Later items whose loads the cold start's objective weighs, per item
/// ([`crate::mass::load_centers`]).
pub const START_LOADS: usize = 64;

/// Components of fewer items start cold from their own centres. Measured
/// (`Family::generate(N, 0..)`, exchanges and time over all rounds, the
/// load-aware start against without it): at 52 items, 12 seeds, deals
/// 1 570 → 1 404 exchanges and mixed piles 7 051 → 5 417, but single piles
/// both ways (the criterion pile, seed 1: deal 154 → 343, mixed 637 →
/// 1 099), no time gained on deals; at 100, 8 seeds, deals 0.46 → 0.37 s,
/// mixed 2.40 → 2.11 s; at 200 deals twice as fast. A tall pile's cold
/// start is where the exchanges grow faster than the items.
pub const START_MIN_ITEMS: usize = 64;

/// The seed's centre-of-mass parameters as the cold start uses them: loads
/// only from items whose centres lie over the item (a centre outside it
/// weighs 0, not the seed's 0.3), and the effective centre kept 30 % of
/// the item's size from its edges (the seed: 10 %). Measured over deals,
/// fans, mixed and thick piles of 200 (`Family::generate(200, 0..4)`,
/// exchanges and time over all rounds): the seed's own parameters made
/// deals 2.7× faster but fans twice as slow (a fan's later cards lie over
/// one side of each card, so its centre went to the edge and the start
/// picked supports the optimum drops); these, with the bound stand-ins of
/// `map_active`, sped up every family (deal 2.01 → 1.04 s, fan 5.17 →
/// 4.57 s, mixed 13.6 → 8.7 s, thick 16.7 → 11.3 s, before thick items
/// were left out of it: see `start_objective`).
pub const START_MASS_PARAMS: SeedMassParams = SeedMassParams { inset_fraction: 0.3, partial_support_weight: 0.0 };

/// The cold start's objective (`pile_lp::solve_pile_with`): each item
/// placed to lower the height of an effective centre of mass — its own
/// weight and the loads of the later items over it — rather than of its
/// own centre alone. The LP's optimum is the same; its start is closer: an
/// item placed for its own weight tips as soon as the pile above loads it,
/// and each such tip is an exchange (measured, `examples/probe`, seed 1,
/// with the seed's parameters: deal 200 4 460 → 414 exchanges, 732 →
/// 144 ms; see [`START_MASS_PARAMS`] for the ones used and
/// [`START_MIN_ITEMS`] for the piles it is used on; BENCHMARKS.md,
/// "a cold start that foresees the loads", for the report's figures).
fn start_objective(items: &[Item]) -> Vec<[f64; 3]> {
    crate::mass::load_centers(items, START_MASS_PARAMS, START_LOADS)
        .iter()
        .zip(items)
        .map(|(p, it)| {
            // Thin items only: the seed's model of loads is a card's (flat,
            // loaded where the later centres lie over it); for tiles, dice
            // and tokens it made the start worse (the report's thick piles
            // of 200: 4 897 items out of equilibrium with it, 4 780 without
            // it for them; mixed 424 → 397).
            let p = if is_thin(it) { *p } else { it.center_2d() };
            [it.mass * (p.x - it.pose.x), it.mass * (p.z - it.pose.z), it.mass]
        })
        .collect()
}

/// `th` moved by the LP's increments.
fn stepped(th: &[Theta], delta: &[Theta]) -> Vec<Theta> {
    th.iter().zip(delta).map(|(t, d)| [t[0] + d[0], t[1] + d[1], t[2] + d[2]]).collect()
}

/// A warm start's walk back to feasibility ([`Budget::walk`]) is abandoned
/// for the cold start once it has taken as many exchanges as the last cold
/// start of its items' component took: a walk abandoned after `w`
/// exchanges costs `w` on top of the cold start, so that bound keeps the
/// worst case at twice the better of the two (the ski-rental argument).
/// The walk a round needs ranges from a fraction of a cold start (fans,
/// deals) to many times one (stacks of cards: a 3 000-card stack's round 1
/// walked 7 322 exchanges where its cold start takes 1 065), so no bound
/// per item serves both (BENCHMARKS.md, session 14).
///
/// Round 0's cold start, at flat poses, costs ~10× less than a later one
/// (the report's deal of 200 k = 23 160 and 1 731; its fan of 200 k = 9
/// 397 and 4 640; a 1 000-card stack's 26 and 351 until session 23, whose
/// later cold starts foresee the loads as round 0's does: 21 and 23), so
/// until a later cold start has been measured, round 0's measure counts
/// [`WALK_FLAT_FACTOR`] times.
pub const WALK_COLD_FACTOR: u32 = 1;

/// How many times round 0's cold start (at flat poses) counts as the
/// measure of a later one ([`WALK_COLD_FACTOR`]). Measured
/// (`examples/probe`, exchanges summed over the report's seeds; unbounded
/// = [`crate::pile_lp::RESTORE_PIVOTS_PER_ITEM`] alone, as before; then 1,
/// 2, 4, 8, 12 and 16, with every later measure counted as often):
///
/// * stacks of 1 000 (6): 11 109; 2 270, 2 704, 3 046, 3 730, 4 414, 5 098;
/// * deals of 200 (34): 36 178; 44 748, 44 035, 42 335, 36 935, 37 575, 38 215;
/// * fans of 200 (34): 78 360; 133 554, 114 167, 91 734, 78 360 at 8.
///
/// At 8, and later measures counted once: a stack of 3 000 7 439 → 4 256
/// (8 for both: 6 386); stacks of 500 (12) 11 965 → 3 806, of 200 (12)
/// 2 170 → 1 179; mixed 100 (42) 69 852, the report's deal of 1 000 and
/// a scatter of 10 000 unchanged; thick 200 (34) 493 319 → 500 659.
pub const WALK_FLAT_FACTOR: u32 = 8;

/// A component whose round 0 ends with every slope below this
/// (dimensionless; 0.06°) counts its round 0 cold start once, not
/// [`WALK_FLAT_FACTOR`] times, as the measure of a later one: its optimum
/// is as flat as the flat start, so later rounds start as near it and
/// their cold starts cost as much (a squared stack of cards, whose round 0
/// ends with slopes of ~1e-9: a 3 000-card stack's round 0 cold start 115
/// exchanges, round 1's 106; its round 1 walk, budgeted at 8 × 115, ran to
/// the end of it). Measured (exchanges over the report's seeds, the
/// threshold at 0.01 for the sweep): stacks of 52 (42 piles) 1 093 → 988,
/// of 200 (12) 448 → 222, a stack of 3 000 856 → 454; deals, fans,
/// scatters, mixed and thick piles of 52 and 200 (mixed and thick of 100)
/// the same layouts.
pub const WALK_FLAT_OPTIMUM_SLOPE: f64 = 1e-3;

/// Exchanges a warm start's walk may always take (so that a walk from a
/// small component, whose cold start took none, is not abandoned at its
/// first exchange).
pub const WALK_MIN_PIVOTS: u32 = 16;

/// How a round's LPs start cold, and what that has cost.
struct ColdStart {
    /// The cold start's objective per item (`start_objective`; empty for
    /// small piles, which start from their own objective).
    objective: Vec<[f64; 3]>,
    /// Exchanges per item the last cold start of each item's component
    /// took, times its factor (NaN before one has).
    cost: Vec<f64>,
    /// Whether no round has been solved yet (its rows are at flat poses).
    flat: bool,
}

impl ColdStart {
    /// The walk budget of a warm start on the component `m`: what a cold
    /// start of its items was measured to cost ([`WALK_COLD_FACTOR`]), or
    /// unbounded (the LP's per-item bound) if one of them never started
    /// cold.
    fn walk_budget(&self, m: &[usize]) -> u32 {
        let mut sum = 0.0;
        for &i in m {
            if self.cost[i].is_nan() {
                return u32::MAX;
            }
            sum += self.cost[i];
        }
        // The cast saturates; the sum is of exchanges, exact in f64.
        (sum as u32).saturating_add(WALK_MIN_PIVOTS)
    }

    /// Records that a cold start of the component `m` took `pivots`;
    /// `flat_optimum`: whether the round ended with every slope of `m`
    /// below [`WALK_FLAT_OPTIMUM_SLOPE`].
    fn measured(&mut self, m: &[usize], pivots: u32, flat_optimum: bool) {
        let factor = if self.flat && !flat_optimum { WALK_FLAT_FACTOR } else { WALK_COLD_FACTOR };
        let per = f64::from(pivots) * f64::from(factor) / m.len() as f64;
        for &i in m {
            self.cost[i] = per;
        }
    }
}

/// A round's LP at `th` on `rows`, warm from the previous round's active
/// rows (`prev`: their kinds and items) where they can all be found again
/// (the optimum moves little between rounds).
fn solve_warm(
    items: &[Item],
    th: &[Theta],
    rows: &[PileRow],
    kinds: &[RowKind],
    (prev_active, prev_up, still): (&[RowKind], &[usize], &[bool]),
    config: &Config,
    cold: &mut ColdStart,
) -> Round {
    // Each item's rows start with its 4 table rows and 5 bounds, then its pairs.
    let start = row_starts(items.len(), rows);
    let warm =
        if prev_active.is_empty() { None } else { map_active(prev_active, prev_up, (rows, kinds, still), &start) };
    solve_round(items, th, rows, warm.as_deref(), config.lp_work_per_row, cold)
}

/// Builds a candidate's rows (into `cand_rows`, `cand_kinds`) and returns
/// the merit's penalty on the overlaps new at it ([`new_overlap_penalty`],
/// against the current `rows`).
#[allow(clippy::too_many_arguments)]
fn rows_and_new_overlaps(
    items: &[Item],
    cand: &[Theta],
    trust: &[f64],
    vertical: bool,
    features: bool,
    rows: &[PileRow],
    cand_rows: &mut Vec<PileRow>,
    cand_kinds: &mut Vec<RowKind>,
    involved: &mut Vec<usize>,
) -> f64 {
    build_rows(items, cand, trust, vertical, features, cand_rows, cand_kinds);
    new_overlap_penalty(items, rows, cand_rows, cand_kinds, involved)
}

fn solve_round(
    items: &[Item],
    th: &[Theta],
    rows: &[PileRow],
    warm: Option<&[usize]>,
    work_per_row: u32,
    cold: &mut ColdStart,
) -> Round {
    let n = items.len();
    let comp = components(n, rows);
    let members = Groups::new(n, || comp.iter().enumerate().map(|(i, &c)| (c, i)));
    let rows_of = Groups::new(n, || rows.iter().enumerate().map(|(id, r)| (comp[r.up], id)));
    // Each row's index within its component's LP.
    let mut lid = vec![0usize; rows.len()];
    for root in 0..n {
        for (k, &id) in rows_of.of(root).iter().enumerate() {
            lid[id] = k;
        }
    }
    // The warm start split by component, in local row ids: one pass over
    // it, not one per component (a 10 000-item scatter has thousands of
    // components: per-component passes over every row took 5.3 s of its
    // 5.4 s layout, against 1.3 s in all before warm starts became the
    // rule in session 6).
    let warm_of = Groups::new(if warm.is_some() { n } else { 0 }, || {
        warm.unwrap_or(&[]).iter().map(|&id| (comp[rows[id].up], lid[id]))
    });
    let mut delta = vec![[0.0; 3]; n];
    let mut forces = Vec::new();
    let mut pivots = 0;
    let mut optimal = true;
    let mut local = vec![usize::MAX; n];
    for root in 0..n {
        let m = members.of(root);
        if m.is_empty() {
            continue;
        }
        for (k, &i) in m.iter().enumerate() {
            local[i] = k;
        }
        let c: Vec<[f64; 3]> = m
            .iter()
            .map(|&i| {
                let (_, g) = com_linear(&items[i], th[i]);
                g.map(|v| v * items[i].mass)
            })
            .collect();
        let lrows: Vec<PileRow> = rows_of
            .of(root)
            .iter()
            .map(|&id| {
                let r = rows[id];
                PileRow { up: local[r.up], down: r.down.map(|d| local[d]), ..r }
            })
            .collect();
        let per = PIVOTS_PER_ITEM;
        // The warm start restricted to this component, in local row ids.
        let start: Option<&[usize]> = warm.and_then(|_| {
            let mine = warm_of.of(root);
            // All of its items' rows, or (a pile that grew, see
            // `PileState`) those of its first items: the LP places the
            // others on top.
            (!mine.is_empty() && mine.len() <= 3 * m.len()).then_some(mine)
        });
        // Work linear in the size of this LP (rows and variables), so no
        // input makes a round super-quadratic (see `Config::lp_work_per_row`).
        let size = (lrows.len() + 3 * m.len()) as u64;
        let budget = Budget {
            pivots: 64 + per * m.len() as u32,
            work: u64::from(work_per_row).saturating_mul(size),
            walk: cold.walk_budget(m),
        };
        // The foreseen loads also steer the cold start that an abandoned
        // walk falls back to (before session 23 it started from the
        // items' own objective: a 3 000-card stack's round 1 cold start
        // took 1 065 exchanges, with the loads 106, as its round 0's 115).
        let cold_c: Vec<[f64; 3]> = if cold.objective.len() == n && m.len() >= START_MIN_ITEMS {
            m.iter().map(|&i| cold.objective[i]).collect()
        } else {
            Vec::new()
        };
        match solve_pile_with(&c, &lrows, start, budget, (!cold_c.is_empty()).then_some(&cold_c[..])) {
            Ok(s) => {
                for (k, &i) in m.iter().enumerate() {
                    delta[i] = s.x[k];
                }
                if s.cold {
                    // The slopes the round ends at (`WALK_FLAT_OPTIMUM_SLOPE`).
                    let slope = m
                        .iter()
                        .zip(&s.x)
                        .fold(0.0f64, |t, (&i, d)| t.max((th[i][0] + d[0]).abs()).max((th[i][1] + d[1]).abs()));
                    cold.measured(m, s.pivots.saturating_sub(s.walked), slope < WALK_FLAT_OPTIMUM_SLOPE);
                }
                forces.extend(s.active.iter().map(|&(lid, l)| (rows_of.of(root)[lid], l)));
                pivots += s.pivots;
                optimal &= s.optimal;
            }
            Err(_) => optimal = false,
        }
    }
    cold.flat = false;
    Round { delta, forces, pivots, optimal }
}

/// The best state seen: its merit, parameters, forces, rows and their kinds.
type Snapshot = (f64, Vec<Theta>, Vec<(usize, f64)>, Vec<PileRow>, Vec<RowKind>);

/// Lays out items in mode `believable`. Returns poses, per-item contact
/// forces, and the diagnostics.
#[must_use]
pub fn layout_believable(items: &[Item], config: &Config) -> (Vec<Pose3>, Vec<Vec<ContactForce>>, BelievableReport) {
    let (poses, forces, report, _) = layout_believable_from(items, config, None);
    (poses, forces, report)
}

/// [`layout_believable`] starting from a previous layout's state, for the
/// items the two share ([`PileState`]); also returns this layout's state.
/// Without a state, or with one that shares no item, it is exactly
/// [`layout_believable`] (same bits).
#[must_use]
pub fn layout_believable_from(
    items: &[Item],
    config: &Config,
    start: Option<&PileState>,
) -> (Vec<Pose3>, Vec<Vec<ContactForce>>, BelievableReport, PileState) {
    // The shared items the state re-based onto another face are laid out
    // as their re-based copies, and their poses mapped back (`rebase`).
    let reused = start.map_or(0, |s| s.shared_prefix(items));
    let charts: Vec<(usize, BottomFace, Item)> =
        start.map(|s| s.rebased.iter().filter(|c| c.0 < reused).cloned().collect()).unwrap_or_default();
    if charts.is_empty() {
        return layout_charted(items, config, start);
    }
    let mut moved = items.to_vec();
    for (i, _, item) in &charts {
        moved[*i] = item.clone();
    }
    let run_start = start.map(PileState::as_run);
    let (mut poses, forces, mut report, mut state) = layout_charted(&moved, config, run_start.as_ref());
    for (i, face, _) in &charts {
        poses[*i] = face.to_item_pose(poses[*i]);
    }
    report.rebased = charts.len() as u32;
    state.items = items.to_vec();
    state.rebased = charts;
    (poses, forces, report, state)
}

/// An item alone in its cluster ([`crate::clusters`]), not re-based: it
/// rests flat on its bottom face on the table, its weight a quarter on
/// each bottom corner. That is the exact optimum of its LP (its centre of
/// mass, the box's centre, lies over the bottom face's centre, so any tilt
/// raises it) and the bilinear split of the weight balances every force
/// and torque exactly, so no round needs to run. The LP itself would end
/// there up to rounding (a poker card 0.7 pm high and tilted by 1e-11,
/// its weight on two diagonal corners), at the fixed cost of a layout:
/// about 17 µs, against the seed's 2 µs, for each of a 52-card scatter's
/// lone cards. `reused`: whether a previous layout's state shares it.
#[must_use]
pub(crate) fn layout_alone(item: &Item, reused: bool) -> (Pose3, Vec<ContactForce>, BelievableReport, PileState) {
    let th = [0.0; 3];
    let pose = pose_of(item, th);
    let quarter = 0.25 * item.mass;
    let corners = item.bbox.corners();
    let contacts = [0, 1, 4, 5]
        .iter()
        .map(|&c| {
            let p = pose.transform_point(corners[c]);
            ContactForce { below: None, point: Vec3::new(p.x, 0.0, p.z), force: quarter, direction: Vec3::Y }
        })
        .collect();
    let report =
        BelievableReport { converged: true, optimal: true, reused: usize::from(reused), ..BelievableReport::default() };
    let state = PileState::without_rows(vec![item.clone()], vec![th]);
    (pose, contacts, report, state)
}

/// [`layout_believable_from`] for items as they are laid out (a re-based
/// item as its copy).
fn layout_charted(
    items: &[Item],
    config: &Config,
    start: Option<&PileState>,
) -> (Vec<Pose3>, Vec<Vec<ContactForce>>, BelievableReport, PileState) {
    // Feature rows in every pile (module doc, Rows between cards; since
    // session 20 in piles with thick items too).
    let first = run(items, config, start, true, RowModel::Features);
    // A pile of cards whose layout ends with an item held by its trust
    // bound is run again with the rows at fixed table points (module doc,
    // Rows between cards); not one whose last LP was not solved (its
    // multipliers are no forces, and a starved budget would only be spent
    // twice). Not a pile with thick items: there the second run was
    // measured to cost twice the rounds for nothing.
    let cards = items.iter().all(is_thin);
    if !cards || first.report.unsettled == 0 || !first.report.optimal {
        return (first.poses, first.forces, first.report, first.state);
    }
    let second = run(items, config, start, true, RowModel::FixedPoints);
    let (iterations, pivots) =
        (first.report.iterations + second.report.iterations, first.report.pivots + second.report.pivots);
    // A reverted polish leaves the whole frictionless optimum (most tilted
    // cards out of balance), one held card only itself and what it carries.
    let worse = |r: &Run| (r.polish_reverted, r.report.unsettled, !r.report.converged);
    let mut kept = if worse(&second) < worse(&first) { second } else { first };
    kept.report.iterations = iterations;
    kept.report.pivots = pivots;
    (kept.poses, kept.forces, kept.report, kept.state)
}

/// How the plane phase linearises the rows between two items' faces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum RowModel {
    /// The gap of the contact's feature (`pair_linear`).
    Features,
    /// The gap at a fixed table point, as every other row.
    FixedPoints,
}

/// One run of the SLP ([`run`]).
struct Run {
    poses: Vec<Pose3>,
    forces: Vec<Vec<ContactForce>>,
    report: BelievableReport,
    state: PileState,
    /// Whether a polish ran and its result was given up for the
    /// frictionless optimum.
    polish_reverted: bool,
}

/// [`layout_believable_from`]; `may_restart`: whether a pile that the exact
/// passes had to move may be laid out once more from there (module doc).
fn run(items: &[Item], config: &Config, start: Option<&PileState>, may_restart: bool, model: RowModel) -> Run {
    let n = items.len();
    let mut th: Vec<Theta> = vec![[0.0; 3]; n];
    // The shared items start where they were, on the rows that held them;
    // the others flat on the table, as from scratch.
    let reused = start.map_or(0, |s| s.shared_prefix(items));
    let mut prev_active: Vec<RowKind> = Vec::new();
    // Which items the last solved round left nearly still (`map_active`).
    let mut still: Vec<bool> = Vec::new();
    let mut prev_up: Vec<usize> = Vec::new();
    if let Some(s) = start.filter(|_| reused > 0) {
        th[..reused].copy_from_slice(&s.th[..reused]);
        for &(kind, up) in s.active.iter().filter(|&&(_, up)| up < reused) {
            prev_active.push(kind);
            prev_up.push(up);
        }
    }
    let mut trust = vec![INITIAL_TRUST_REGION; n];
    // Only a component of START_MIN_ITEMS or more uses it, and none can be
    // larger than the pile: a smaller pile skips the overlap pass.
    let mut cold = ColdStart {
        objective: if n >= START_MIN_ITEMS { start_objective(items) } else { Vec::new() },
        cost: vec![f64::NAN; n],
        flat: true,
    };
    // A layout from a state budgets its walks by the state's measures of
    // the cold start (`PileState::cold`); an item the state lacks, by the
    // mean of those it has (from scratch, nothing changes).
    if let Some(s) = start.filter(|_| reused > 0) {
        let known: Vec<f64> = s.cold.iter().take(reused).flatten().copied().collect();
        if !known.is_empty() {
            let mean = known.iter().sum::<f64>() / known.len() as f64;
            for (i, c) in cold.cost.iter_mut().enumerate() {
                *c = if i < reused { s.cold.get(i).copied().flatten().unwrap_or(mean) } else { mean };
            }
        }
    }
    let mut rows = Vec::new();
    let mut kinds = Vec::new();
    // The rows at the candidate poses (built to judge it; the next round's
    // rows when it is accepted) and which rows the next round starts from.
    let mut cand_rows: Vec<PileRow> = Vec::new();
    let mut cand_kinds: Vec<RowKind> = Vec::new();
    let mut next = NextRows::Build;
    let mut involved: Vec<usize> = Vec::new();
    let mut report = BelievableReport::default();
    let mut forces = Vec::new();
    // The flat start's merit (finite, every overlap penalised) is only
    // needed if round 0's LP is not solved; it is computed then, because
    // it is the costliest merit there is: in an aligned stack every item
    // starts coinciding with every other (2 000 cards: 2 million pairs).
    let mut current_merit: Option<f64> = None;
    let mut best: Snapshot = (f64::INFINITY, Vec::new(), Vec::new(), Vec::new(), Vec::new());
    report.reused = reused;
    let total_mass: f64 = items.iter().map(|it| it.mass).sum();
    let all_thin = items.iter().all(is_thin);
    let mut stalled = 0u32;
    let mut closing = 0u32;
    let mut vertical = false;
    let mut plane_best: Option<Snapshot> = None;
    // Whether `best` is a polished state (its pair forces vertical).
    let mut best_vertical = false;
    let mut polish_reverted = false;
    let features = model == RowModel::Features;
    let mut prev_polish_delta: Option<Vec<Theta>> = None;
    // Each item's last accepted polish step (none before the first).
    let mut polish_prev: Vec<Theta> = Vec::new();
    for iter in 0..config.max_iterations.max(1) + POLISH_ROUNDS.max(CLOSING_ROUNDS) {
        if iter >= config.max_iterations.max(1) && !vertical {
            // At the bound: the closing rounds (`CLOSING_ROUNDS`), then stop.
            if closing == CLOSING_ROUNDS {
                break;
            }
            if closing == 0 {
                for t in &mut trust {
                    *t = t.min(CLOSING_TRUST_REGION);
                }
            }
            closing += 1;
        }
        // Rows depend on the trust regions only through the bounds' right-hand
        // sides, so a round after a rejection (same poses) or after an
        // accepted candidate (whose rows were built to judge it) patches
        // those instead of building again.
        match next {
            NextRows::Build => build_rows(items, &th, &trust, vertical, features, &mut rows, &mut kinds),
            NextRows::Candidate => {
                core::mem::swap(&mut rows, &mut cand_rows);
                core::mem::swap(&mut kinds, &mut cand_kinds);
                set_bounds(&mut rows, &kinds, &trust);
            }
            NextRows::Current => set_bounds(&mut rows, &kinds, &trust),
        }
        let round = solve_warm(items, &th, &rows, &kinds, (&prev_active, &prev_up, &still), config, &mut cold);
        prev_active = round.forces.iter().map(|&(id, _)| kinds[id]).collect();
        still = round.delta.iter().map(|d| d[0].abs().max(d[1].abs()) < STILL_SLOPE).collect();
        prev_up = round.forces.iter().map(|&(id, _)| rows[id].up).collect();
        report.iterations = iter + 1;
        report.pivots += round.pivots;
        report.rows = rows.len();
        forces = round.forces;
        // Does a trust bound hold an item up at this round's optimum? (The
        // polish and the stall tests below ask; rows and forces stay as
        // they are until the next round.)
        let any_held = held_items(items, &rows, &kinds, &forces).next().is_some();
        // Trust-region SLP with a merit function (Fletcher 1982, in
        // spirit): the candidate is accepted only if it lowers potential
        // energy plus a penalty on exact penetration and on overlaps new at
        // the candidate (`new_overlap_penalty`); otherwise the trust
        // regions shrink and the round is solved again from the same poses.
        // Round 0 (from the flat start, which is itself infeasible: a tall
        // stack's penalised overlaps weigh less than its real height) is
        // accepted when its LP was solved; an unsolved one must lower the
        // merit like any other (accepting it regardless cost the thick
        // family: 140 of 208 items out of equilibrium against 126, tilt p95
        // 49° against 22°).
        let biggest = round.delta.iter().flatten().fold(0.0f64, |m, d| m.max(d.abs()));
        // The polish's tail (module doc, The polish's tail): a polish round
        // whose LP kept its active set steps along the last such round's
        // step, scaled to the limit of their ratio.
        let same_set = vertical && round.optimal && round.pivots == 0;
        let factor = prev_polish_delta
            .as_deref()
            .filter(|_| same_set && biggest >= CONVERGED_STEP)
            .and_then(|prev| polish_extrapolation(prev, &round.delta));
        let mut cand = match factor {
            Some(f) => stepped(&th, &round.delta.iter().map(|d| d.map(|x| x * f)).collect::<Vec<Theta>>()),
            None => stepped(&th, &round.delta),
        };
        // A round the LP could not finish (pivot budget, a singular
        // refactorisation) still ends at a feasible point of its rows: it is
        // judged by the same merit, but never widens a trust region.
        // The merit also weighs the overlaps that are new at the candidate
        // (pairs without rows here, which the LP could not see): a later item
        // that ends up under an earlier one does not intersect it, so exact
        // penetration alone let such steps through (module doc).
        // (Not for a last step, below [`CONVERGED_STEP`], or in the polish
        // below [`POLISH_CONVERGED_MOTION_M`]: nothing can newly overlap by
        // more than touching within it, and no round follows.)
        let small = if vertical {
            step_motion(items, &round.delta) < POLISH_CONVERGED_MOTION_M
        } else {
            biggest < CONVERGED_STEP
        };
        let last = iter > 0 && round.optimal && small;
        // Restoration (module doc): the candidate is judged, and taken,
        // as the nearest pile above it that intersects nothing, so its
        // merit is its energy.
        involved.clear();
        let unrestored = cand.clone();
        restore(items, &mut cand, config.spatial_index);
        // How far restoration moved an item (straight up: only heights).
        let restored_by = cand.iter().zip(&unrestored).fold(0.0f64, |m, (c, u)| m.max((c[2] - u[2]).abs()));
        let cand_base = energy(items, &cand);
        // Will the polish start from this candidate, if it is accepted
        // (below: the same test)? Then the rows built here to judge it are
        // the polish's own (its first round patches only their bounds,
        // `NextRows::Candidate`), not the plane phase's, which it would
        // build again: what the merit reads of them, which pairs have rows
        // and their gaps at the candidate, is the same in both
        // linearisations (a 52-card deal: 4 → 3 row builds, the same bits).
        let polish_next = !vertical
            && closing == 0
            && iter > 0
            && round.optimal
            && biggest < POLISH_START_STEP
            && any_tilted(&cand)
            && !any_held;
        let mut cand_rows_vertical = vertical || polish_next;
        let mut cand_merit = if last {
            cand_base
        } else {
            cand_base
                + rows_and_new_overlaps(
                    items,
                    &cand,
                    &trust,
                    cand_rows_vertical,
                    features,
                    &rows,
                    &mut cand_rows,
                    &mut cand_kinds,
                    &mut involved,
                )
        };
        let slack = ACCEPT_SLACK_M * items.iter().map(|it| it.mass).fold(0.0, f64::max);
        // A polish round has no merit to lower (module doc). Round 0 is
        // accepted when solved from a previous layout's state too: its new
        // items start flat on the table, under the pile, and the merit
        // would weigh their lift against a penetration penalty (a 200-card
        // fan rejected the lift of its last card eight times over, and the
        // exact pass lifted it 82 mm instead).
        let mut accept = ((iter == 0 || vertical) && round.optimal)
            || cand_merit <= *current_merit.get_or_insert_with(|| merit(items, &th)) + slack;
        let mut corrected_step = false;
        // Second-order correction (module doc): a step rejected for the
        // energy its restoration added is corrected from where it went.
        if !accept && !vertical && !last && involved.is_empty() {
            cand_rows_vertical = false;
            build_rows(items, &unrestored, &trust, vertical, features, &mut cand_rows, &mut cand_kinds);
            let fix = solve_warm(
                items,
                &unrestored,
                &cand_rows,
                &cand_kinds,
                (&prev_active, &prev_up, &still),
                config,
                &mut cold,
            );
            report.pivots += fix.pivots;
            let mut corrected = stepped(&unrestored, &fix.delta);
            restore(items, &mut corrected, config.spatial_index);
            let fixed_merit = energy(items, &corrected)
                + rows_and_new_overlaps(
                    items,
                    &corrected,
                    &trust,
                    vertical,
                    features,
                    &rows,
                    &mut cand_rows,
                    &mut cand_kinds,
                    &mut involved,
                );
            // Only a corrected point that lowers the merit (module doc).
            if fix.optimal && current_merit.is_some_and(|m| fixed_merit < m) {
                accept = true;
                cand = corrected;
                cand_merit = fixed_merit;
                corrected_step = true;
            } else {
                // Rejected as the first candidate was: for its energy.
                involved.clear();
            }
        }
        if accept {
            prev_polish_delta = (same_set && factor.is_none()).then(|| round.delta.clone());
            for j in 0..n {
                let d = round.delta[j];
                // Grow a trust region its step ran into.
                if vertical {
                    // The polish has no merit to tell a good step from a
                    // bad one (module doc): a step that runs into its trust
                    // region and turns back halves it, so a two-cycle damps
                    // out; one that runs on keeps it.
                    let back = polish_prev.get(j).is_none_or(|p| p[0] * d[0] + p[1] * d[1] < 0.0);
                    if round.optimal && back && (0..2).any(|k| d[k].abs() >= 0.99 * trust[j]) {
                        trust[j] *= 0.5;
                    }
                } else if closing == 0 && round.optimal && (0..2).any(|k| d[k].abs() >= 0.99 * trust[j]) {
                    trust[j] = (trust[j] * 2.0).min(MAX_TRUST_REGION);
                }
            }
            if vertical {
                polish_prev.clone_from(&round.delta);
            }
            // A corrected step is taken, but the linearisation was poor
            // over these regions: they shrink as for a rejection (module
            // doc, Second-order correction; a region the first step ran
            // into has just doubled, so it ends halved).
            if corrected_step {
                for t in &mut trust {
                    *t *= 0.25;
                }
            }
            let gain = current_merit.map_or(f64::INFINITY, |m| m - cand_merit);
            // A flat optimum, in a pile of cards (`STALLED_PREDICTED_GAIN_M`).
            let flat = !vertical
                && all_thin
                && !any_held
                && predicted_gain(items, &th, &round.delta) < STALLED_PREDICTED_GAIN_M * total_mass;
            th = cand;
            next = if last { NextRows::Build } else { NextRows::Candidate };
            current_merit = Some(cand_merit);
            // Into the last best's buffers (`clone_from`): a new copy each
            // round freed the old one, and at a 200-card stack's size (its
            // rows ~1 MB) every free went back to the system and every copy
            // page-faulted its way in again.
            best.0 = cand_merit;
            best.1.clone_from(&th);
            best.2.clone_from(&forces);
            best.3.clone_from(&rows);
            best.4.clone_from(&kinds);
            best_vertical = vertical;
            // The report describes the state returned: was its LP solved?
            report.optimal = round.optimal;
            // Not a step its restoration moved: the LP's forces are those
            // of the unrestored candidate, and the rows there may not see
            // what the lift put an item on (a tile lifted 0.85 mm onto a
            // card's edge, held by its table rows' forces: test
            // `a_tile_the_last_steps_restoration_lifted_is_not_left_there`).
            let done = iter > 0 && round.optimal && small && restored_by <= RESTART_TOLERANCE_M;
            // Solved rounds that no longer lower the merit measurably: the
            // steps only zig-zag about a local optimum (a 100-card deal ran
            // its 24 rounds changing the merit by < 1e-5 each).
            stalled =
                if iter > 0 && round.optimal && (gain < STALLED_GAIN_M * total_mass || flat) { stalled + 1 } else { 0 };
            // The frictionless optimum: polish it (module doc), unless no
            // item is tilted (flat, the two linearisations agree to
            // within slope × size: an aligned 52-card stack took 40 % longer
            // for a polish round that changed nothing).
            let tilted = || any_tilted(&th);
            // Nor a pile some item of which a bound holds up: such polishes
            // ran all their rounds to be reverted (skipping them left every
            // equilibrium count measured the same: thick 52 seeds 0–11,
            // mixed 52 seeds 0–41, fans, deals and mixed of 100 seeds 0–9,
            // fans of 200; worst rounds per layout thick 33 → 24, mixed
            // 52 35 → 27, deal 100 28 → 18).
            let held = || any_held;
            let near = iter > 0 && round.optimal && biggest < POLISH_START_STEP;
            if closing == 0 && !vertical && (near || stalled >= STALLED_ROUNDS) && tilted() && !held() {
                vertical = true;
                for t in &mut trust {
                    *t = t.min(POLISH_TRUST_REGION);
                }
                plane_best = Some(best.clone());
                stalled = 0;
                // The polish's rows have other gradients: built for the
                // candidate already, or now.
                next = if cand_rows_vertical && !last { NextRows::Candidate } else { NextRows::Build };
                continue;
            }
            // A stall, or a step below the tolerance, while items still
            // lean on their trust bounds is not rest: their regions, shrunk
            // by rejections of other items' steps, go back to the initial
            // one and the SLP goes on (module doc, Held items).
            if closing == 0 && !vertical && (done || stalled >= STALLED_ROUNDS) && held() {
                let mut reopened = false;
                for up in held_items(items, &rows, &kinds, &forces) {
                    if trust[up] < INITIAL_TRUST_REGION {
                        trust[up] = INITIAL_TRUST_REGION;
                        reopened = true;
                    }
                }
                if reopened {
                    stalled = 0;
                    continue;
                }
            }
            if done || (!vertical && stalled >= STALLED_ROUNDS) {
                report.converged = true;
                break;
            }
        } else {
            next = NextRows::Current;
            // Rejected only for new overlaps: only the items in them shrink
            // their trust regions (a 200-card deal whose first steps made
            // one such overlap crawled on with every region shrunk, 96 of
            // its cards left out of equilibrium).
            let only_overlaps = current_merit.is_some_and(|m| cand_base <= m + slack);
            if involved.is_empty() || !only_overlaps {
                for t in &mut trust {
                    *t *= 0.25;
                }
            } else {
                for &j in &involved {
                    trust[j] *= 0.25;
                }
            }
            if trust.iter().all(|&t| t < MIN_TRUST_REGION) {
                // Nothing better within a hair of here: a local optimum.
                report.converged = round.optimal;
                break;
            }
        }
    }
    // A polish that did not settle, or (in a pile with a thick item) that
    // ends with more items held by a trust bound than the frictionless
    // optimum (module doc, The vertical-force polish): the frictionless
    // optimum stands.
    let held_in = |(_, _, forces, rows, kinds): &Snapshot| held_items(items, rows, kinds, forces).count();
    let worse = !all_thin && plane_best.as_ref().is_some_and(|p| held_in(&best) > held_in(p));
    if vertical && (!report.converged || worse) {
        if let Some(b) = plane_best.take() {
            best = b;
            best_vertical = false;
            polish_reverted = true;
            report.converged = true;
        }
    }
    if best.0.is_finite() {
        (_, th, forces, rows, kinds) = best;
    }
    // Items a bound still holds, with nothing on them: each to rest alone
    // (module doc, Held items at rest alone). Not in a polished state,
    // whose forces are vertical where the single item's LP's are not.
    if !best_vertical {
        rest_alone(items, &mut th, &mut rows, &mut kinds, &mut forces, features);
    }
    let state_of = |th: &[Theta], forces: &[(usize, f64)], rows: &[PileRow], kinds: &[RowKind]| PileState {
        items: items.to_vec(),
        rebased: Vec::new(),
        th: th.to_vec(),
        active: forces.iter().filter(|&&(id, _)| id < rows.len()).map(|&(id, _)| (kinds[id], rows[id].up)).collect(),
        kept: None,
        cold: cold.cost.iter().map(|&c| (!c.is_nan()).then_some(c)).collect(),
    };
    // A polished pile leaves its frictionless optimum (the poses and rows
    // before the polish): the next layout's plane phase starts at its own
    // optimum and only the new load moves it, before it polishes again
    // (measured: criterion's 200th card dropped on a deal of 200 98.0 →
    // 80.1 ms; on mixed piles of 200, seeds 1–3, median 263 → 193 ms; the
    // same items out of equilibrium).
    let state = match plane_best {
        Some((_, pth, pforces, prows, pkinds)) => state_of(&pth, &pforces, &prows, &pkinds),
        None => state_of(&th, &forces, &rows, &kinds),
    };
    let mut poses: Vec<Pose3> = items.iter().zip(&th).map(|(it, &t)| pose_of(it, t)).collect();
    report.max_lift = lift_clear(items, &mut poses, config.spatial_index, true);
    report.max_settle = settle_down(items, &mut poses, config.spatial_index);
    if may_restart && report.max_lift.max(report.max_settle) > RESTART_TOLERANCE_M {
        // The SLP ended where the exact passes had to move items, so its
        // forces are not those of the pile returned (module doc, Restart):
        // once more, from its state restored and settled (both straight up
        // or down, so the 2D poses stay).
        restore(items, &mut th, config.spatial_index);
        move_vertically(items, &mut th, |poses| {
            settle_down(items, poses, config.spatial_index);
        });
        let from = PileState::without_rows(items.to_vec(), th);
        let mut again = run(items, config, Some(&from), false, model);
        again.report.reused = report.reused;
        again.report.iterations += report.iterations;
        again.report.pivots += report.pivots;
        again.report.restarted = true;
        return again;
    }
    // Forces per item, from the last round's multipliers.
    let mut per: Vec<Vec<ContactForce>> = vec![Vec::new(); n];
    let mut held = vec![false; n];
    let boxes: Vec<Obb> = items.iter().zip(&poses).map(|(it, &p)| Obb::new(it, p)).collect();
    for (id, l) in forces {
        if !(l > 0.0) {
            continue;
        }
        let r = rows[id];
        // A force of a row whose contact is open at the poses returned
        // (module doc, Open contacts) is not a force on this pile: left
        // out, and its item counted with those the layout did not rest.
        let (gap, separating) = match kinds[id] {
            RowKind::Table(_) => (boxes[r.up].lowest(), Vec3::Y),
            RowKind::Pair { below, .. } | RowKind::Side { below, .. } => {
                let (gap, axis) = separation(&boxes[r.up], &boxes[below]);
                (gap, -axis)
            }
            RowKind::Bound(_) => (0.0, Vec3::Y),
        };
        if gap > crate::check::CONTACT_TOLERANCE_M {
            if !held[r.up] {
                held[r.up] = true;
                report.unsettled += 1;
            }
            continue;
        }
        match kinds[id] {
            RowKind::Table(c) => {
                let point = poses[r.up].transform_point(items[r.up].bbox.corners()[c]);
                per[r.up].push(ContactForce { below: None, point, force: l, direction: Vec3::Y });
            }
            RowKind::Pair { below, point, faces: (fi, gj) } => {
                // On the face of the row (a side face of a tilted box is
                // not its bottom plane: the bottom plane's height there was
                // up to 45 cm off, over the report's thick piles of 52),
                // pushed along the normal of the face below.
                let plane = if gj == BOTTOM_FACE {
                    Plane::from_point_normal(poses[r.up].transform_point(items[r.up].bbox.min), poses[r.up].up())
                } else {
                    face_plane(&items[r.up], poses[r.up], gj)
                };
                let direction = if best_vertical {
                    Vec3::Y
                } else if fi == TOP_FACE {
                    poses[below].up()
                } else {
                    face_plane(&items[below], poses[below], fi).normal
                };
                let on_below = |p: Vec3| boxes[below].inflated(crate::check::CONTACT_TOLERANCE_M).contains(p);
                let mut at = point.with_y(plane.height_at(point));
                if !on_below(at) {
                    // The row's table point, fixed where it was built, has
                    // slid off the face below with the last step (module
                    // doc of `side_force_point`): its nearest point of the
                    // two faces' overlap at the poses returned; where the
                    // faces are apart there too, the contact is open (its
                    // boxes touch elsewhere): left out, as above.
                    let shadow = |k: usize, id: usize| {
                        let corners = items[k].bbox.corners();
                        let w = face_corners(id / 2, id % 2 == 1).map(|c| poses[k].transform_point(corners[c]).xz());
                        ConvexPolygon::new(&w).ok()
                    };
                    if let Some(cell) = shadow(below, fi).zip(shadow(r.up, gj)).and_then(|(a, b)| a.intersection(&b)) {
                        let v = nearest_in(&cell, point);
                        at = Vec3::new(v.x, plane.height_at(v), v.z);
                    }
                    if !on_below(at) {
                        if !held[r.up] {
                            held[r.up] = true;
                            report.unsettled += 1;
                        }
                        continue;
                    }
                }
                per[r.up].push(ContactForce { below: Some(below), point: at, force: l, direction });
            }
            RowKind::Side { below, point, axis } => {
                // The multiplier is the force along the axis; its vertical
                // part, as for every other contact.
                let point =
                    side_force_point(&boxes[r.up], &boxes[below], axis, separating, poses[r.up].transform_point(point));
                per[r.up].push(ContactForce { below: Some(below), point, force: l * axis.y, direction: axis });
            }
            RowKind::Bound(_) => {
                if l > UNSETTLED_FORCE * items[r.up].mass && !held[r.up] {
                    held[r.up] = true;
                    report.unsettled += 1;
                }
            }
        }
    }
    Run { poses, forces: per, report, state, polish_reverted }
}

/// A layout whose exact passes lift or lower an item by more than this
/// many metres (the base length, [`crate::tolerance::LINEAR_SLOP_M`]: what
/// "floating" and "penetrating" mean) is run once more from there
/// (module doc, Restart).
pub const RESTART_TOLERANCE_M: f64 = crate::tolerance::LINEAR_SLOP_M;

/// Rounds an SLP that reaches [`Config::max_iterations`](crate::Config)
/// without converging takes after it, with every slope's trust region at
/// most [`CLOSING_TRUST_REGION`], no polish and no region growing. The
/// state at the bound comes from a step of up to a tenth of a radian, whose
/// linearisation error leaves the contacts the LP counted on micrometres
/// open (a card carrying a heap on a die's corner, 4 µm off it: the check
/// then finds nothing under the heap) and the exact pass lifts; a step
/// within 1e-4 has an error of ~1e-9 m, so the closing rounds' contacts are
/// the geometry's. Measured (thick piles of 52, seeds 0–41, with the exact
/// lift of `lift_clear`; items out of equilibrium): 0 rounds 848, 1 → 790,
/// 2 → 775, 4 → 772; 2 rounds with regions of 1e-3 812, of 1e-5 815; thick
/// 100, seeds 0–7, 400 → 381; mixed 100 (seeds 0–11) and 200 (1–3)
/// unchanged; piles that converge never reach it.
pub const CLOSING_ROUNDS: u32 = 2;

/// Trust region of the closing rounds ([`CLOSING_ROUNDS`]), rad.
pub const CLOSING_TRUST_REGION: f64 = 1e-4;

/// Rounds the vertical-force polish may take beyond
/// [`Config::max_iterations`](crate::Config): the layout's rounds in all are
/// at most their sum, so a polish that starts early has the frictionless
/// SLP's unused rounds too (the report's deal of 200, k = 0: 3 rounds, then
/// 37 of polish, which ended in a two-cycle and was given up). Its
/// steps shrink linearly, not quadratically (the rows' points move with the
/// poses, which neither linearisation follows): a 200-card fan's fell by
/// ×0.6 a round, so 8 rounds left 5 of 6 such fans unpolished.
pub const POLISH_ROUNDS: u32 = 16;

/// The frictionless SLP hands over to the polish once a solved round's
/// step is below this (radians about, and metres), not only below
/// [`CONVERGED_STEP`]: near its optimum the plane phase converges about
/// quadratically (a 52-card deal's steps 6.4e-2, 6.1e-5, 3.4e-8; a
/// scatter's 1.2e-2, 8.4e-7, 5.2e-12), so a step of 1e-4 leaves it within
/// about 1e-6 of its optimum, well inside the polish's first trust region
/// ([`POLISH_TRUST_REGION`]), and the round that would only confirm it is
/// the polish's first instead (the polish re-linearises everything and
/// confirms its own result). Measured (`examples/probe F 52 1`, rounds and
/// callgrind instructions, against handing over at [`CONVERGED_STEP`]):
/// deal 4 → 3 rounds, 117.3 → 111.9 M; scatter 4 → 3, 11.70 → 10.28 M;
/// fan 6 → 5, 359.4 → 343.7 M; mixed 7 → 7 (seed 1 at 52 each). Items out of equilibrium
/// (exact-cone check, the report's seeds) unchanged on deals, fans, mixed
/// and scatters of 52 (42 piles each), deals, fans and mixed of 100 (10)
/// and deals and mixed of 200 (34); fans of 200 (34) 437 → 436. 1e-5 kept
/// the deal at 4 rounds; 1e-3 saved no more rounds than 1e-4 on these.
pub const POLISH_START_STEP: f64 = 1e-4;

/// A pile whose thin items all have slopes below this (dimensionless) is
/// not polished: the gradients of the two linearisations differ by slope ×
/// size, here < 1e-8 m per unit of step. Until session 26 it was 1e-9, and
/// a stack of 10 000 cards, whose slopes after its plane phase are
/// rounding up to 2.9e-9 (3 m of cards), ran a polish round more (3 rounds,
/// 506 exchanges, 2.4–2.9 s; now 2 rounds, 500, 2.2 s). Deals, fans,
/// scatters, stacks and mixed piles of 52 (12 seeds), thick 52 (4), deals
/// of 200 (3), stacks and scatters of 200 (4) and 1 000 (2), fans of 100
/// (4): the same bits.
pub const POLISH_MIN_SLOPE: f64 = 1e-7;

/// The polish starts with every slope's trust region at most this (rad):
/// a vertical-force equilibrium is a small correction of the frictionless
/// one (a 52-card fan's first polish step: 0.0024), and from the plane
/// phase's wider regions (up to [`MAX_TRUST_REGION`]) 200-card fans ran
/// into two-cycles of 0.08 rad. Measured (fans of 200, 6 of the report's
/// seeds, items out of equilibrium): no cap 278, 0.01 → 108, 0.03 → 102;
/// 0.01 left 13 of 1 000 out in fans of 100 (seeds 0–9) where 0.03 left 0.
pub const POLISH_TRUST_REGION: f64 = 0.03;

/// Two polish steps are one mode when their cosine is at least this in
/// magnitude (module doc, The polish's tail).
pub const POLISH_EXTRAPOLATION_MIN_COSINE: f64 = 0.99;

/// The ratio ρ of two polish steps of one mode is trusted between these
/// (the step is then scaled by 1 / (1 − ρ), between 0.53 and 5).
pub const POLISH_EXTRAPOLATION_RATIO: (f64, f64) = (-0.9, 0.8);

/// The factor that takes the polish step `delta` to the limit of the
/// geometric sequence it and the step before it (`prev`) begin, or `None`
/// when they are not one mode (module doc, The polish's tail).
fn polish_extrapolation(prev: &[Theta], delta: &[Theta]) -> Option<f64> {
    let (mut dot, mut n0, mut n1) = (0.0, 0.0, 0.0);
    for (a, b) in prev.iter().flatten().zip(delta.iter().flatten()) {
        dot += a * b;
        n0 += a * a;
        n1 += b * b;
    }
    if !(n0 > 0.0 && n1 > 0.0) {
        return None;
    }
    let cos = dot / (n0 * n1).sqrt();
    // The signed ratio of the steps along their common direction.
    let rho = dot / n0;
    let (lo, hi) = POLISH_EXTRAPOLATION_RATIO;
    (cos.abs() >= POLISH_EXTRAPOLATION_MIN_COSINE && (lo..=hi).contains(&rho)).then(|| 1.0 / (1.0 - rho))
}

/// Whether some item leans by more than [`POLISH_MIN_SLOPE`] (a pile that
/// none does is not polished).
fn any_tilted(th: &[Theta]) -> bool {
    th.iter().any(|t| t[0].abs().max(t[1].abs()) > POLISH_MIN_SLOPE)
}

/// The merit of a state: potential energy (Σ mass × height of the centre of
/// mass) plus [`PENETRATION_PENALTY`] × Σ mass × exact penetration (into
/// other items or the table).
fn merit(items: &[Item], th: &[Theta]) -> f64 {
    let poses: Vec<Pose3> = items.iter().zip(th).map(|(it, &t)| pose_of(it, t)).collect();
    let m = crate::check::penetrations(items, &poses);
    items
        .iter()
        .zip(&poses)
        .zip(&m)
        .map(|((it, p), im)| {
            it.mass * (p.transform_point(it.bbox.center()).y + PENETRATION_PENALTY * (im.penetration + im.below_table))
        })
        .sum()
}

/// The potential energy of a state: Σ mass × height of the centre of mass
/// (the merit of a state that intersects nothing).
fn energy(items: &[Item], th: &[Theta]) -> f64 {
    items.iter().zip(th).map(|(it, &t)| it.mass * pose_of(it, t).transform_point(it.bbox.center()).y).sum()
}

/// Restoration (module doc): lifts each item of `th`, in placement order,
/// straight up by what clears it of the table and the earlier items, by
/// raising its height `e` (the 2D pose and the slopes stay).
fn restore(items: &[Item], th: &mut [Theta], indexed: bool) {
    move_vertically(items, th, |poses| {
        lift_clear(items, poses, indexed, false);
    });
}

/// Runs a pass that moves poses only straight up or down (restoration's
/// lift, the settling pass) on the poses of `th`, and takes each item's
/// vertical move into its height `e`.
fn move_vertically(items: &[Item], th: &mut [Theta], pass: impl FnOnce(&mut [Pose3])) {
    let mut poses: Vec<Pose3> = items.iter().zip(th.iter()).map(|(it, &t)| pose_of(it, t)).collect();
    let before: Vec<f64> = poses.iter().map(|p| p.position.y).collect();
    pass(&mut poses);
    for ((t, p), y) in th.iter_mut().zip(&poses).zip(before) {
        t[2] += p.position.y - y;
    }
}

/// The items a trust-region bound holds up in a round's forces (a bound's
/// multiplier above [`UNSETTLED_FORCE`] of the item's weight), once per
/// bound row.
fn held_items<'a>(
    items: &'a [Item],
    rows: &'a [PileRow],
    kinds: &'a [RowKind],
    forces: &'a [(usize, f64)],
) -> impl Iterator<Item = usize> + 'a {
    forces
        .iter()
        .filter(move |&&(id, l)| {
            matches!(kinds[id], RowKind::Bound(_)) && l > UNSETTLED_FORCE * items[rows[id].up].mass
        })
        .map(move |&(id, _)| rows[id].up)
}

/// Where a round's rows come from.
#[derive(Clone, Copy)]
enum NextRows {
    /// Built at the round's poses.
    Build,
    /// The accepted candidate's rows.
    Candidate,
    /// The previous round's (its candidate was rejected: same poses).
    Current,
}

/// Sets the slope bounds' right-hand sides to the trust regions (the
/// height bounds do not depend on them).
fn set_bounds(rows: &mut [PileRow], kinds: &[RowKind], trust: &[f64]) {
    for (r, k) in rows.iter_mut().zip(kinds) {
        if let RowKind::Bound(slot) = k {
            if *slot < 4 {
                r.rhs = -trust[r.up];
            }
        }
    }
}

/// [`PENETRATION_PENALTY`] × Σ mass × how far each item's lower faces lie
/// below an earlier item's upper faces at the candidate, over the pairs of
/// `cand` that have no rows in `old` — overlaps new at the candidate, which
/// the LP could not see. Mixed 52 seed 11: a 3 mm token tilted 19° beside
/// a tarot card, with no rows between them, was flattened by the step until
/// its shadow met the card's — with its bottom 7.2 mm under the card's top
/// there. The two do not intersect, so the exact penetration did not
/// penalise it, and every later candidate that lifted the token out raised
/// the energy and was rejected: 17 items ended out of equilibrium.
fn new_overlap_penalty(
    items: &[Item],
    old: &[PileRow],
    cand: &[PileRow],
    cand_kinds: &[RowKind],
    involved: &mut Vec<usize>,
) -> f64 {
    involved.clear();
    // `build_rows` writes each item's rows together, in placement order, so
    // the old pairs of an item are one slice, and its few lower items a
    // short list made once per item: no sorted list of every old pair,
    // rebuilt for each candidate (callgrind, a card dropped on a laid-out
    // 200-card deal with `layout_from`: 1 377 → 1 347 M instructions, the
    // same bits).
    let start = row_starts(items.len(), old);
    let mut downs: Vec<usize> = Vec::new();
    let mut downs_of = usize::MAX;
    let mut worst = vec![0.0f64; items.len()];
    for (r, k) in cand.iter().zip(cand_kinds) {
        if let RowKind::Pair { below, .. } = k {
            if !(r.rhs > 0.0) {
                continue;
            }
            if downs_of != r.up {
                downs_of = r.up;
                downs.clear();
                for d in old[start[r.up]..start[r.up + 1]].iter().filter_map(|o| o.down) {
                    if !downs.contains(&d) {
                        downs.push(d);
                    }
                }
            }
            if !downs.contains(below) {
                worst[r.up] = worst[r.up].max(r.rhs);
                involved.push(r.up);
                involved.push(*below);
            }
        }
    }
    items.iter().zip(&worst).map(|(it, &w)| it.mass * PENETRATION_PENALTY * w).sum()
}

/// A trust-region bound whose multiplier exceeds this fraction of the
/// item's weight holds the item up ([`BelievableReport::unsettled`]).
pub const UNSETTLED_FORCE: f64 = 1e-9;

/// Weight of exact penetration against height in the merit function
/// (dimensionless): a micrometre of overlap costs like 0.1 mm of height.
pub const PENETRATION_PENALTY: f64 = 100.0;

/// A round is accepted when it raises the merit by at most this many metres
/// times the largest item's mass (10 µm): linearisation leaves
/// sub-micrometre overlaps the exact pass removes, and a strict decrease
/// would reject the very steps that converge. (Scaled by the largest mass,
/// not the total: with the total, a 100-card deal flipped forever between
/// two states 0.35 mm·mass apart, each within the other's slack.)
pub const ACCEPT_SLACK_M: f64 = 1e-5;

/// An accepted, solved round that lowers the merit by less than this many
/// metres per unit of total mass (0.1 µm of mean height) has stalled.
pub const STALLED_GAIN_M: f64 = 1e-7;

/// In a pile of thin items only ([`THIN_ITEM_RATIO`]) that no trust bound
/// holds up, an accepted, solved round of the plane phase whose LP
/// predicted its step to lower the potential energy by less than this many
/// metres per unit of total mass (the base length,
/// [`crate::tolerance::LINEAR_SLOP_M`], of mean height) has stalled too,
/// whatever its candidate gained. A card's centre of mass lies on its
/// bottom plane to within half its thickness, so the LP's objective hardly
/// sees a card's slopes, and where the pile is nearly at rest its optimum
/// is flat along them: the SLP then wanders (the report's deal of 200,
/// k = 27: in its last rounds each step moved the median card 0.1–0.5 mm
/// for a predicted gain of 1–5e-5 of a merit of 5.29, total mass 200,
/// which restoration turned into a loss as often as not). The report's
/// deal of 200, k = 15, took 51 rounds (both row models, each ending with
/// a card held by a trust bound; 2 cards out of equilibrium); now 9,
/// nothing held, every card in equilibrium (test
/// `deal_200_report_pile_15_stops_on_a_flat_optimum_before_a_trust_bound_holds_a_card`).
/// k = 27 has a card held from early on, so the rule never applies there;
/// k = 3 now ends with one held (0 → 1 card out). Measured (the report's
/// seeds; items out of equilibrium, not reported past friction, with the
/// reported ones held): deals of 200 (34 piles) 5, 4, 4 → 4, 3, 3 and SLP
/// rounds 541 → 470; fans of 200 160, 2, 0 → 160,
/// 2, 0 and rounds 1 068 → 1 001; fans of 100 0 → 0 (318 → 314 rounds);
/// deals of 100, and deals and fans of 10 and 52 (42 piles each), the same
/// bits; criterion's card dropped on deals of 200 (seeds 1–8) 56 → 49
/// rounds. Without the held-bound condition: deals of 200 3, 2, 2 (454
/// rounds), but a deal of 100 (k = 6) whose stall reopened a held card's
/// region wandered to the round bound in both row models and kept the
/// card held (deals of 100: 0 → 1); at 3 µm, deals of 200 2, 1, 1 (361
/// rounds), fans 166, 1, 0 (980); at 10 µm, deals 3, 2, 2 (337). With
/// thick items too (not only thin ones; no held-bound condition), mixed
/// piles of 100 went 53, 49, 33 → 58, 54, 35 and thick piles of 52 460,
/// 209, 120 → 469, 216, 129: their items still tip where the gain is
/// small.
pub const STALLED_PREDICTED_GAIN_M: f64 = crate::tolerance::LINEAR_SLOP_M;

/// What the LP predicted a step `delta` from `th` to lower the pile's
/// potential energy by (mass times height, to first order).
fn predicted_gain(items: &[Item], th: &[Theta], delta: &[Theta]) -> f64 {
    -items
        .iter()
        .zip(th)
        .zip(delta)
        .map(|((it, &t), d)| {
            let (_, g) = com_linear(it, t);
            it.mass * (g[0] * d[0] + g[1] * d[1] + g[2] * d[2])
        })
        .sum::<f64>()
}

/// After this many stalled rounds in a row the SLP stops as converged.
pub const STALLED_ROUNDS: u32 = 2;

/// The SLP stops when every trust region has shrunk below this (rad).
pub const MIN_TRUST_REGION: f64 = 1e-6;

/// Rounds of each item's SLP in `rest_alone` (module doc, Held items at
/// rest alone).
pub const REST_ALONE_ROUNDS: u32 = 32;

/// The items the pile's SLP left held by a trust bound (module doc, Held
/// items at rest alone) and that nothing later touches (within the contact
/// tolerance, [`crate::check::CONTACT_TOLERANCE_M`]), each brought to rest
/// alone, in placement order, every other item fixed: an SLP of its own
/// three parameters, whose rows are the pile's for it alone
/// ([`build_rows_of`]) and whose LP is [`crate::simplex::solve_lp3`]. A
/// candidate is lifted straight up clear of the table and the items below
/// (as restoration lifts), then lowered straight down onto the first thing
/// it meets, and taken if it lowers the item's centre of mass without
/// touching a later item or lying under an earlier one's overhang
/// ([`under_overhang`]); otherwise the trust region shrinks fourfold. The
/// item's rows and forces then replace its own in `rows`, `kinds` and
/// `forces`: those of its LP at the pose it ends in, with the closing
/// rounds' trust region ([`CLOSING_TRUST_REGION`]); where that LP has no
/// solution, the item goes back to where it started, with the pile's rows
/// and forces.
///
/// Not kept (session 26): bringing to rest the same way, on rows
/// linearised as vertical gaps (side contacts' too, so every force is
/// vertical and friction alone must take what the fixed 2D pose took), the
/// items that nothing later touches and whose own vertical-gap LP leans on
/// a slope bound (the report's thick piles of 52: a die whose only support
/// is a side contact across an axis of y 0.46, a tile held by a thrust of
/// 10 times its weight along one). Out with those reported past friction
/// held, thick 52 9 → 10, thick 100 41 → 40: such a die's candidates rose
/// where its contact slid down the steep face (the linearisation of a
/// vertical gap there is poor), and a re-based die tipping toward its next
/// face crept by 0.6 in slope a round for a few micrometres of height. With
/// the 2D pose fixed, an item resting on one line contact with its centre
/// of mass off the line has no pose at rest nearby; the layout lists it.
fn rest_alone(
    items: &[Item],
    th: &mut [Theta],
    rows: &mut Vec<PileRow>,
    kinds: &mut Vec<RowKind>,
    forces: &mut Vec<(usize, f64)>,
    features: bool,
) {
    let n = items.len();
    let mut held: Vec<usize> = held_items(items, rows, kinds, forces).collect();
    if held.is_empty() {
        return;
    }
    held.sort_unstable();
    held.dedup();
    let mut boxes: Vec<Obb> = items.iter().zip(th.iter()).map(|(it, &t)| Obb::new(it, pose_of(it, t))).collect();
    let mut aabbs: Vec<(Vec3, Vec3)> = boxes.iter().map(Obb::aabb).collect();
    let mut trust = vec![0.0; n];
    let (mut jr, mut jk) = (Vec::new(), Vec::new());
    let (mut cr, mut ck) = (Vec::new(), Vec::new());
    let mut near: Vec<usize> = Vec::new();
    // Whether box `bj` (item j's) comes within `tol` of a later item.
    let touches_later = |boxes: &[Obb], aabbs: &[(Vec3, Vec3)], j: usize, bj: &Obb, tol: f64| {
        let bounds = bj.aabb();
        (j + 1..n).any(|l| !bounds3_apart(&aabbs[l], &bounds, tol) && separation(bj, &boxes[l]).0 <= tol)
    };
    let lp_of = |jr: &[PileRow], j: usize, t: Theta| {
        let (_, g) = com_linear(&items[j], t);
        let lp: Vec<crate::simplex::Row3> = jr.iter().map(|r| (r.g_up, r.rhs)).collect();
        crate::simplex::solve_lp3(g.map(|x| x * items[j].mass), &lp)
    };
    for j in held {
        if touches_later(&boxes, &aabbs, j, &boxes[j], crate::check::CONTACT_TOLERANCE_M) {
            continue;
        }
        let height = |t: Theta| pose_of(&items[j], t).transform_point(items[j].bbox.center()).y;
        let start = th[j];
        let mut region = INITIAL_TRUST_REGION;
        trust[j] = region;
        build_rows_of(items, th, &trust, (false, features), Some(j), &mut jr, &mut jk);
        for _ in 0..REST_ALONE_ROUNDS {
            let Ok(sol) = lp_of(&jr, j, th[j]) else { break };
            if sol.x.iter().all(|d| d.abs() < CONVERGED_STEP) {
                break;
            }
            let mut cand = [th[j][0] + sol.x[0], th[j][1] + sol.x[1], th[j][2] + sol.x[2]];
            // Up, clear of what lies below, as restoration lifts.
            near.clear();
            near.extend(0..j);
            let mut clear = false;
            let (old_box, old_aabb) = (boxes[j], aabbs[j]);
            for _ in 0..LIFT_ROUNDS {
                boxes[j] = Obb::new(&items[j], pose_of(&items[j], cand));
                aabbs[j] = boxes[j].aabb();
                match clearing_step(&boxes, &aabbs, j, &near, Vec3::Y) {
                    Some(0.0) => {
                        clear = true;
                        break;
                    }
                    // A hair more than needed, as `lift_clear` lifts.
                    Some(d) => cand[2] += d * (1.0 + 1e-9) + 1e-15,
                    None => break,
                }
            }
            if clear {
                // Then down onto the first thing it meets (the LP's step
                // can leave it hanging over its supports).
                let mut drop = boxes[j].lowest().max(0.0);
                for i in (0..n).filter(|&i| i != j) {
                    if drop > SETTLE_TOLERANCE_M && overlap_xz(aabbs[i], aabbs[j]) {
                        if let Some(t) = crate::check::drop_onto(&boxes[j], &boxes[i]) {
                            drop = drop.min(t);
                        }
                    }
                }
                if drop > SETTLE_TOLERANCE_M {
                    cand[2] -= drop;
                    boxes[j] = Obb::new(&items[j], pose_of(&items[j], cand));
                    aabbs[j] = boxes[j].aabb();
                }
            }
            let mut accept = clear && height(cand) < height(th[j]) && !touches_later(&boxes, &aabbs, j, &boxes[j], 0.0);
            if accept {
                // Not under an earlier item's overhang: the drop can take
                // a candidate that slid off its support below the edge of
                // an earlier item over it, where the rows say "on top"
                // and no LP step can get it out (the report's thick pile
                // k = 2 of 52: token 23 off the nine of hearts, item 21,
                // onto the jack of spades, item 10, 2.1 mm under the
                // nine's edge; its closing LP had no solution).
                let current = th[j];
                th[j] = cand;
                build_rows_of(items, th, &trust, (false, features), Some(j), &mut cr, &mut ck);
                accept = !under_overhang(&cr, &ck);
                th[j] = if accept { cand } else { current };
            }
            if accept {
                core::mem::swap(&mut jr, &mut cr);
                core::mem::swap(&mut jk, &mut ck);
                if (0..2).any(|k| sol.x[k].abs() >= 0.99 * region) {
                    region = (region * 2.0).min(MAX_TRUST_REGION);
                }
            } else {
                (boxes[j], aabbs[j]) = (old_box, old_aabb);
                region *= 0.25;
                if region < MIN_TRUST_REGION {
                    break;
                }
            }
            trust[j] = region;
            set_bounds(&mut jr, &jk, &trust);
        }
        // Its rows and forces where it ended; where its LP there has no
        // solution, it goes back to where it started, whose rows and
        // forces the pile's are.
        trust[j] = CLOSING_TRUST_REGION;
        set_bounds(&mut jr, &jk, &trust);
        match lp_of(&jr, j, th[j]) {
            Ok(sol) => {
                forces.retain(|&(id, _)| rows[id].up != j);
                let base = rows.len();
                rows.extend_from_slice(&jr);
                kinds.extend_from_slice(&jk);
                forces.extend(sol.basis.iter().zip(&sol.mu).map(|(&b, &mu)| (base + b, mu)));
            }
            Err(_) => {
                th[j] = start;
                boxes[j] = Obb::new(&items[j], pose_of(&items[j], start));
                aabbs[j] = boxes[j].aabb();
            }
        }
        trust[j] = 0.0;
    }
}

/// Whether one of an item's rows (`rest_alone`'s, built at a pose clear of
/// every earlier item) puts it below an earlier item's upper surface by more
/// than [`crate::tolerance::LINEAR_SLOP_M`]: the two do not intersect, so it
/// is under the earlier one's overhang.
fn under_overhang(rows: &[PileRow], kinds: &[RowKind]) -> bool {
    rows.iter().zip(kinds).any(|(r, k)| matches!(k, RowKind::Pair { .. }) && r.rhs > crate::tolerance::LINEAR_SLOP_M)
}
