-- railwear job store on PostgreSQL: the same tables, columns and rules as
-- migrations/sqlite/ (one migration here for both of those). Times are Unix milliseconds
-- (BIGINT); f64 arrays are little-endian BYTEA (8 bytes per value, exact); every integer is
-- BIGINT so that both backends decode into the same domain types.

CREATE TABLE studies (
    -- Insertion order; the opaque list cursor.
    seq               BIGINT GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    -- Public id (UUID v4, text).
    id                TEXT    NOT NULL UNIQUE,
    name              TEXT    NOT NULL,
    -- The normalised study spec (JSON; seeds as a list).
    spec_json         TEXT    NOT NULL,
    -- The expanded points (JSON).
    points_json       TEXT    NOT NULL,
    runs              BIGINT  NOT NULL CHECK (runs >= 1),
    idempotency_key   TEXT    UNIQUE,
    created_ms        BIGINT  NOT NULL
);

CREATE TABLE jobs (
    seq               BIGINT GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    id                TEXT    NOT NULL UNIQUE,
    name              TEXT    NOT NULL,
    status            TEXT    NOT NULL
                      CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
    -- The normalised job spec (JSON), the only input of the computation.
    spec_json         TEXT    NOT NULL,
    -- Train labels in spec order (JSON array of strings): the order of the force arrays.
    train_labels_json TEXT    NOT NULL,
    iterations        BIGINT  NOT NULL CHECK (iterations >= 1),
    passes_per_iteration DOUBLE PRECISION NOT NULL,
    iterations_done   BIGINT  NOT NULL DEFAULT 0,
    cumulative_passes DOUBLE PRECISION NOT NULL DEFAULT 0,
    attempts          BIGINT  NOT NULL DEFAULT 0,
    max_attempts      BIGINT  NOT NULL CHECK (max_attempts >= 1),
    cancel_requested  BOOLEAN NOT NULL DEFAULT FALSE,
    -- Lease: the fencing token of the worker that owns the job, and when the lease ends.
    lease_owner       TEXT,
    lease_expires_ms  BIGINT,
    error             TEXT,
    idempotency_key   TEXT    UNIQUE,
    created_ms        BIGINT  NOT NULL,
    updated_ms        BIGINT  NOT NULL,
    started_ms        BIGINT,
    finished_ms       BIGINT,
    -- A study's runs are deleted with it.
    study_id          TEXT    REFERENCES studies (id) ON DELETE CASCADE,
    CHECK ((status = 'running') = (lease_owner IS NOT NULL))
);

-- The claim's index: the oldest queued job first.
CREATE INDEX jobs_queued ON jobs (seq) WHERE status = 'queued';
CREATE INDEX jobs_by_status ON jobs (status, seq);
CREATE INDEX jobs_running_lease ON jobs (lease_expires_ms) WHERE status = 'running';
CREATE INDEX jobs_finished ON jobs (finished_ms) WHERE finished_ms IS NOT NULL;
CREATE INDEX jobs_by_study ON jobs (study_id) WHERE study_id IS NOT NULL;

-- One row per stored iteration, written in the same transaction as the progress update.
CREATE TABLE iterations (
    job_id            TEXT    NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    iteration         BIGINT  NOT NULL CHECK (iteration >= 1),
    cumulative_passes DOUBLE PRECISION NOT NULL,
    result_json       TEXT    NOT NULL,
    roughness_db      BYTEA   NOT NULL,
    growth_per_pass   BYTEA   NOT NULL,
    force_db          BYTEA   NOT NULL,
    mean_depth_m      DOUBLE PRECISION NOT NULL,
    rms_fluctuation_m DOUBLE PRECISION NOT NULL,
    max_fluctuation_m DOUBLE PRECISION NOT NULL,
    contact_lost      BOOLEAN NOT NULL,
    window_x0_m       DOUBLE PRECISION NOT NULL,
    dx_m              DOUBLE PRECISION NOT NULL,
    window_profile    BYTEA   NOT NULL,
    created_ms        BIGINT  NOT NULL,
    PRIMARY KEY (job_id, iteration)
);

-- The state needed to resume a job: the whole rail profile after `iteration`.
CREATE TABLE job_state (
    job_id            TEXT    PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
    iteration         BIGINT  NOT NULL,
    cumulative_passes DOUBLE PRECISION NOT NULL,
    profile           BYTEA   NOT NULL
);

-- Which job computes each (point, seed) of a study; identical runs share one job.
CREATE TABLE study_runs (
    study_id          TEXT    NOT NULL REFERENCES studies (id) ON DELETE CASCADE,
    point_index       BIGINT  NOT NULL,
    seed_index        BIGINT  NOT NULL,
    seed              BIGINT  NOT NULL,
    point_key         TEXT    NOT NULL,
    job_id            TEXT    NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    PRIMARY KEY (study_id, point_index, seed_index)
);
CREATE INDEX study_runs_by_job ON study_runs (job_id);
