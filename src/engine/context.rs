//! The track context: everything about a track that does not depend on the traffic or the
//! rail profile — the FE model, its first-order modal basis and the moving-load data of the
//! interaction — built once and shared (`Arc`) by every job, report case and receptance
//! request on the same track. Building it is the expensive part of a job (0.3 s for the
//! undamped canonical track, 3–4 s with the continuous damper beam; see `benches/track.rs`).
//!
//! [`ContextCache`] keeps the most recently used contexts, keyed by [`TrackKey`]: a SHA-256
//! digest of the canonical JSON of the track and modal parameters, so two specs that describe
//! the same track (whatever their other fields) share one context. Concurrent requests for the
//! same missing key build it once: the others wait for that build (`quick_cache`'s
//! placeholder guard).

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use faer::c64;
use serde::Serialize;
use sha2::{Digest, Sha256};

use super::error::EngineError;
use crate::physics::interaction::MovingLoadModel;
use crate::physics::modal::{ModalBasis, ModalParams};
use crate::physics::receptance::{
    PinnedPinned, ReceptanceError, Route, find_pinned_pinned, pinned_pinned_grid, point_receptances,
};
use crate::physics::track::{TrackModel, TrackParams};

/// Canonical identity of a track context: SHA-256 (hex) of the JSON of
/// `{"track": TrackParams, "modal": ModalParams}`. Serde writes struct fields in declaration
/// order and floats with the shortest round-trip form, so equal parameters give equal keys and
/// any changed bit of a parameter gives a different key.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TrackKey(String);

impl TrackKey {
    /// The key of `track` with the modal basis controls `modal`.
    pub fn of(track: &TrackParams, modal: &ModalParams) -> Self {
        #[derive(Serialize)]
        struct Canonical<'a> {
            track: &'a TrackParams,
            modal: &'a ModalParams,
        }
        // Serialising plain numeric structs cannot fail; a failure would only merge keys of
        // unserialisable values, never split equal ones, so it maps to the empty document.
        let json = serde_json::to_vec(&Canonical { track, modal }).unwrap_or_default();
        let digest = Sha256::digest(&json);
        let mut hex = String::with_capacity(64);
        for b in digest {
            hex.push_str(&format!("{b:02x}"));
        }
        Self(hex)
    }

    /// The hex digest.
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl std::fmt::Display for TrackKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0[..12])
    }
}

/// One track, built once: FE model, modal basis and moving-load model.
pub struct TrackContext {
    key: TrackKey,
    params: TrackParams,
    modal_params: ModalParams,
    model: TrackModel,
    basis: ModalBasis,
    moving: MovingLoadModel,
    build_s: f64,
    heap_bytes: usize,
}

impl std::fmt::Debug for TrackContext {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TrackContext")
            .field("key", &self.key)
            .field("dofs", &self.model.ndof())
            .field("modal_states", &self.moving.states())
            .field("build_s", &self.build_s)
            .finish()
    }
}

impl TrackContext {
    /// Builds the FE model of `track`, its modal basis with `modal`, and the moving-load
    /// model of the interaction.
    pub fn build(track: &TrackParams, modal: &ModalParams) -> Result<Self, EngineError> {
        let t0 = Instant::now();
        let model = TrackModel::new(track)?;
        let basis = ModalBasis::new(&model, modal)?;
        let moving = MovingLoadModel::new(&model, &basis);
        let heap_bytes = basis.heap_bytes()
            + moving.heap_bytes()
            + model.mass.heap_bytes()
            + model.damping.heap_bytes()
            + model.stiffness.heap_bytes();
        Ok(Self {
            key: TrackKey::of(track, modal),
            params: *track,
            modal_params: *modal,
            model,
            basis,
            moving,
            build_s: t0.elapsed().as_secs_f64(),
            heap_bytes,
        })
    }

    /// Heap memory the context holds, bytes: its modal basis, the moving-load model and the
    /// FE matrices (the rest is small). What [`ContextCache::with_budget_bytes`] weighs.
    pub fn heap_bytes(&self) -> usize {
        self.heap_bytes
    }

    /// The canonical key.
    pub fn key(&self) -> &TrackKey {
        &self.key
    }

    /// The track parameters.
    pub fn params(&self) -> &TrackParams {
        &self.params
    }

    /// The modal basis controls.
    pub fn modal_params(&self) -> &ModalParams {
        &self.modal_params
    }

    /// The FE model.
    pub fn model(&self) -> &TrackModel {
        &self.model
    }

    /// The modal basis.
    pub fn basis(&self) -> &ModalBasis {
        &self.basis
    }

    /// The moving-load model of the interaction.
    pub fn moving(&self) -> &MovingLoadModel {
        &self.moving
    }

    /// Wall time of the build, s.
    pub fn build_s(&self) -> f64 {
        self.build_s
    }

    /// Point receptances H(x, x; f), m/N, by the modal route at the rail nodes nearest to each
    /// of `x_m`, one curve per position over `freqs_hz`.
    pub fn point_receptances(
        &self,
        x_m: &[f64],
        freqs_hz: &[f64],
    ) -> Result<Vec<Vec<c64>>, ReceptanceError> {
        let nodes: Vec<usize> = x_m.iter().map(|x| self.model.nearest_node(*x)).collect();
        Ok(point_receptances(&self.model, Route::Modal(&self.basis), &nodes, freqs_hz)?.curves)
    }

    /// The pinned–pinned antiresonance of the point receptance above the sleeper at `x_m`
    /// (docs/model.md §3: the most prominent minimum of |H| between 500 and 1400 Hz on a 1 Hz
    /// grid), by the modal route; `None` when the search range holds no minimum.
    pub fn pinned_pinned(&self, x_m: f64) -> Result<Option<PinnedPinned>, ReceptanceError> {
        let grid = pinned_pinned_grid();
        let curves = self.point_receptances(&[x_m], &grid)?;
        Ok(curves.first().and_then(|c| find_pinned_pinned(&grid, c)))
    }
}

/// A bounded, thread-safe cache of track contexts with a build counter.
pub struct ContextCache {
    cache: quick_cache::sync::Cache<TrackKey, Arc<TrackContext>, Weight>,
    builds: AtomicU64,
    hits: AtomicU64,
}

/// What one cached context weighs: 1 (a cache bounded in contexts) or its heap bytes (a cache
/// bounded in memory).
#[derive(Clone, Copy, Debug)]
struct Weight {
    by_bytes: bool,
}

impl quick_cache::Weighter<TrackKey, Arc<TrackContext>> for Weight {
    fn weight(&self, _: &TrackKey, ctx: &Arc<TrackContext>) -> u64 {
        if self.by_bytes {
            (ctx.heap_bytes() as u64).max(1)
        } else {
            1
        }
    }
}

/// Where a context came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Provenance {
    /// Built by this call.
    Built,
    /// Found in the cache (or built by a concurrent call this one waited for).
    Cached,
}

impl Provenance {
    /// `built` or `cached` (log fields, metric labels).
    pub fn name(self) -> &'static str {
        match self {
            Provenance::Built => "built",
            Provenance::Cached => "cached",
        }
    }
}

impl ContextCache {
    /// A cache holding about `capacity` contexts (at least 1). A context of the canonical
    /// track takes 5–40 MB (the modal shapes), so the service default is 16.
    pub fn new(capacity: usize) -> Self {
        let capacity = capacity.max(1);
        Self::weighted(capacity, capacity as u64, Weight { by_bytes: false })
    }

    /// A cache holding contexts up to `budget_bytes` of their [`TrackContext::heap_bytes`]
    /// (past it, quick_cache's scan-resistant eviction chooses what goes); a context larger
    /// than the whole budget is built and returned but not kept.
    pub fn with_budget_bytes(budget_bytes: u64) -> Self {
        Self::weighted(16, budget_bytes.max(1), Weight { by_bytes: true })
    }

    fn weighted(estimated_items: usize, capacity: u64, weight: Weight) -> Self {
        // One shard: quick_cache splits its capacity between shards, and a shard smaller than
        // one context would keep none; the builds take seconds, so the lock is never the cost.
        let options = quick_cache::OptionsBuilder::new()
            .estimated_items_capacity(estimated_items)
            .weight_capacity(capacity)
            .shards(1)
            .build();
        let cache = match options {
            Ok(o) => quick_cache::sync::Cache::with_options(
                o,
                weight,
                Default::default(),
                Default::default(),
            ),
            // The options above are always valid (capacity ≥ 1, one shard).
            Err(_) => quick_cache::sync::Cache::with_weighter(estimated_items, capacity, weight),
        };
        Self {
            cache,
            builds: AtomicU64::new(0),
            hits: AtomicU64::new(0),
        }
    }

    /// The context of `track` with `modal`, built on the calling thread if it is not cached.
    /// A failed build is not cached.
    pub fn get_or_build(
        &self,
        track: &TrackParams,
        modal: &ModalParams,
    ) -> Result<(Arc<TrackContext>, Provenance), EngineError> {
        let key = TrackKey::of(track, modal);
        let mut built = false;
        let ctx = self.cache.get_or_insert_with(&key, || {
            built = true;
            TrackContext::build(track, modal).map(Arc::new)
        })?;
        let provenance = if built {
            self.builds.fetch_add(1, Ordering::Relaxed);
            Provenance::Built
        } else {
            self.hits.fetch_add(1, Ordering::Relaxed);
            Provenance::Cached
        };
        Ok((ctx, provenance))
    }

    /// The context of `track` with `modal` if it is cached (never builds).
    pub fn get(&self, track: &TrackParams, modal: &ModalParams) -> Option<Arc<TrackContext>> {
        self.cache.get(&TrackKey::of(track, modal))
    }

    /// Contexts built so far.
    pub fn builds(&self) -> u64 {
        self.builds.load(Ordering::Relaxed)
    }

    /// Requests answered from the cache so far.
    pub fn hits(&self) -> u64 {
        self.hits.load(Ordering::Relaxed)
    }

    /// Contexts held now.
    pub fn len(&self) -> usize {
        self.cache.len()
    }

    /// Whether the cache is empty.
    pub fn is_empty(&self) -> bool {
        self.cache.is_empty()
    }
}
