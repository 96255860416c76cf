-- Studies: a base spec × axes × seeds, expanded into ordinary jobs (one per point and seed).

CREATE TABLE studies (
    -- Insertion order; the opaque list cursor.
    seq               INTEGER PRIMARY KEY AUTOINCREMENT,
    -- Public id (UUID v4, text).
    id                TEXT    NOT NULL UNIQUE,
    name              TEXT    NOT NULL,
    -- The normalised study spec (JSON; seeds as a list): expanding it again gives the points.
    spec_json         TEXT    NOT NULL,
    -- The expanded points (JSON: index, axis values, baseline flags), for views and results.
    points_json       TEXT    NOT NULL,
    -- Runs (points × seeds) the study is made of.
    runs              INTEGER NOT NULL CHECK (runs >= 1),
    idempotency_key   TEXT    UNIQUE,
    created_ms        INTEGER NOT NULL
);

-- A job that is a run of a study belongs to it (deleted with it).
ALTER TABLE jobs ADD COLUMN study_id TEXT REFERENCES studies (id) ON DELETE CASCADE;
CREATE INDEX jobs_by_study ON jobs (study_id) WHERE study_id IS NOT NULL;

-- Which job computes each (point, seed) of a study; identical runs share one job.
CREATE TABLE study_runs (
    study_id          TEXT    NOT NULL REFERENCES studies (id) ON DELETE CASCADE,
    point_index       INTEGER NOT NULL,
    seed_index        INTEGER NOT NULL,
    seed              INTEGER NOT NULL,
    -- SHA-256 of the run's normalised job spec.
    point_key         TEXT    NOT NULL,
    job_id            TEXT    NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    PRIMARY KEY (study_id, point_index, seed_index)
) WITHOUT ROWID;
