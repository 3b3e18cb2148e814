//! The whole world as bytes, and a world rebuilt or rolled back from them, bit for bit.

use isoswarm_core::sealed;
use rapier2d::prelude::RigidBodyHandle;

use super::step::{StepScratch, Todo};
use super::{PhysicsWorld, derived};
use crate::error::WorldError;

/// Kind and format version of a sealed [`PhysicsWorld::snapshot`].
const SNAPSHOT_TAG: [u8; 4] = *b"ISWD";
const SNAPSHOT_FORMAT: u32 = 3;

/// [`WorldConfig`](crate::config::WorldConfig) through its TOML text (Rust prints floats so that they read back exactly).
pub(super) mod config_as_toml {
    use crate::config::WorldConfig;
    use serde::{Deserialize, Deserializer, Serializer, de::Error as _, ser::Error as _};

    pub fn serialize<S: Serializer>(c: &WorldConfig, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&toml::to_string(c).map_err(S::Error::custom)?)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<WorldConfig, D::Error> {
        let text = String::deserialize(d)?;
        toml::from_str(&text).map_err(D::Error::custom)
    }
}

impl PhysicsWorld {
    /// The whole state of the world as bytes: the rapier sets, broad and narrow phase (with
    /// their contact caches, which warm-start the solver), the configuration, every per-robot
    /// buffer (commands, pending pushes, ground truth, odometry and its scale errors, quarantine
    /// flags), both noise generators mid-stream, and the time.
    ///
    /// [`Self::restore`] or [`Self::from_snapshot`] of these bytes continues bit for bit as this
    /// world would. The format is postcard, sealed with a tag, a version and a checksum ([`isoswarm_core::sealed`]); it is meant for this build (a
    /// rollback, an FMU state), not as an archive format across versions.
    pub fn snapshot(&self) -> Vec<u8> {
        let out = sealed::begin(SNAPSHOT_TAG, SNAPSHOT_FORMAT);
        // Serialising plain data into a Vec cannot fail.
        let out = postcard::to_extend(self, out).expect("the world state is always serialisable");
        sealed::finish(out)
    }

    /// A world rebuilt from [`Self::snapshot`] bytes (any configuration, any slot count).
    pub fn from_snapshot(bytes: &[u8]) -> Result<Self, WorldError> {
        let bad = |m: String| WorldError::BadSnapshot(m);
        let body = sealed::open(SNAPSHOT_TAG, SNAPSHOT_FORMAT, "world", bytes).map_err(bad)?;
        let mut w: PhysicsWorld = postcard::from_bytes(body)
            .map_err(|e| bad(format!("the {} bytes do not decode: {e}", bytes.len())))?;
        w.config
            .validate()
            .map_err(|e| bad(format!("its configuration is invalid: {e}")))?;
        let n = w.bodies.len();
        let per_slot = [
            ("quarantine flags", w.is_quarantined.len()),
            ("commands", w.commands.len()),
            ("pushes", w.pushes.len()),
            ("ground truth", w.truth.x.len()),
            ("odometry", w.estimate.x.len()),
            ("wheel speeds", w.wheel_ground_speeds.len()),
            ("odometry scale errors", w.odo_scale.len()),
            ("regions", w.region.len()),
            ("ghosts", w.ghosts.len()),
        ];
        if let Some((what, len)) = per_slot.iter().find(|(_, len)| *len != n) {
            return Err(bad(format!(
                "it has {len} {what} for {n} robot slots (corrupt)"
            )));
        }
        let regions = if w.cut.is_some() { 2 } else { 1 };
        if w.regions.len() != regions {
            return Err(bad(format!(
                "it has {} rapier worlds for {regions} regions (corrupt)",
                w.regions.len()
            )));
        }
        for (i, h) in w.bodies.iter().enumerate() {
            let r = w.region[i] as usize;
            let in_region = |r: usize, h: RigidBodyHandle| {
                w.regions.get(r).is_some_and(|w| w.bodies.get(h).is_some())
            };
            if let Some(h) = h
                && !in_region(r, *h)
            {
                return Err(bad(format!(
                    "slot {i} names a body that is not in it (corrupt)"
                )));
            }
            if let Some(g) = w.ghosts[i]
                && (h.is_none() || !in_region(1 - r.min(1), g))
            {
                return Err(bad(format!(
                    "slot {i} names a ghost that is not in it (corrupt)"
                )));
            }
        }
        w.geom = derived(&w.config);
        w.scratch = vec![StepScratch::default(); n];
        w.todo = vec![Todo::Skip; n];
        Ok(w)
    }

    /// Rolls this world back (or forward) to [`Self::snapshot`] bytes of a world with the same
    /// configuration and the same number of robot slots; on error the world is unchanged.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), WorldError> {
        let w = Self::from_snapshot(bytes)?;
        if w.bodies.len() != self.bodies.len() {
            return Err(WorldError::BadSnapshot(format!(
                "the snapshot has {} robot slots, this world {}",
                w.bodies.len(),
                self.bodies.len()
            )));
        }
        if w.config != self.config {
            return Err(WorldError::BadSnapshot(format!(
                "the snapshot is of a world with another configuration{}",
                if w.config.seed != self.config.seed {
                    format!(" (seed {}, this world {})", w.config.seed, self.config.seed)
                } else {
                    String::new()
                }
            )));
        }
        let (parallel_min_slots, split_min_robots) =
            (self.parallel_min_slots, self.split_min_robots);
        *self = w;
        self.parallel_min_slots = parallel_min_slots;
        self.split_min_robots = split_min_robots;
        Ok(())
    }
}
