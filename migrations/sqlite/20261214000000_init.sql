-- railwear job store. Times are Unix milliseconds (INTEGER); f64 arrays are little-endian
-- BLOBs (8 bytes per value, exact).

CREATE TABLE jobs (
    -- Insertion order; the opaque list cursor.
    seq               INTEGER PRIMARY KEY AUTOINCREMENT,
    -- Public id (UUID v4, text).
    id                TEXT    NOT NULL UNIQUE,
    name              TEXT    NOT NULL,
    status            TEXT    NOT NULL
                      CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
    -- The normalised job spec (JSON), the only input of the computation.
    spec_json         TEXT    NOT NULL,
    -- Train labels in spec order (JSON array of strings): the order of the force BLOBs.
    train_labels_json TEXT    NOT NULL,
    iterations        INTEGER NOT NULL CHECK (iterations >= 1),
    passes_per_iteration REAL NOT NULL,
    -- Progress: the last stored iteration and the wheel passages it represents.
    iterations_done   INTEGER NOT NULL DEFAULT 0,
    cumulative_passes REAL    NOT NULL DEFAULT 0,
    attempts          INTEGER NOT NULL DEFAULT 0,
    max_attempts      INTEGER NOT NULL CHECK (max_attempts >= 1),
    cancel_requested  INTEGER NOT NULL DEFAULT 0,
    -- Lease: the fencing token of the worker that owns the job, and when the lease ends.
    lease_owner       TEXT,
    lease_expires_ms  INTEGER,
    error             TEXT,
    idempotency_key   TEXT    UNIQUE,
    created_ms        INTEGER NOT NULL,
    updated_ms        INTEGER NOT NULL,
    started_ms        INTEGER,
    finished_ms       INTEGER,
    CHECK ((status = 'running') = (lease_owner IS NOT NULL))
);

CREATE INDEX jobs_by_status ON jobs (status, seq);
CREATE INDEX jobs_running_lease ON jobs (lease_expires_ms) WHERE status = 'running';
CREATE INDEX jobs_finished ON jobs (finished_ms) WHERE finished_ms IS NOT NULL;

-- One row per stored iteration, written in the same transaction as the progress update.
CREATE TABLE iterations (
    job_id            TEXT    NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    iteration         INTEGER NOT NULL CHECK (iteration >= 1),
    cumulative_passes REAL    NOT NULL,
    -- The engine's IterationResult exactly as serialised (served verbatim).
    result_json       TEXT    NOT NULL,
    -- 20 band levels, dB re 1 µm, longest wavelength first.
    roughness_db      BLOB    NOT NULL,
    -- 20 growth rates, per wheel passage.
    growth_per_pass   BLOB    NOT NULL,
    -- Force levels, dB re 1 N: train-major, then leading/trailing, then 20 bands.
    force_db          BLOB    NOT NULL,
    mean_depth_m      REAL    NOT NULL,
    rms_fluctuation_m REAL    NOT NULL,
    max_fluctuation_m REAL    NOT NULL,
    contact_lost      INTEGER NOT NULL,
    -- Rail profile over the result window after this iteration, m, from window_x0_m every dx_m.
    window_x0_m       REAL    NOT NULL,
    dx_m              REAL    NOT NULL,
    window_profile    BLOB    NOT NULL,
    created_ms        INTEGER NOT NULL,
    PRIMARY KEY (job_id, iteration)
) WITHOUT ROWID;

-- The state needed to resume a job: the whole rail profile after `iteration`.
CREATE TABLE job_state (
    job_id            TEXT    PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
    iteration         INTEGER NOT NULL,
    cumulative_passes REAL    NOT NULL,
    profile           BLOB    NOT NULL
) WITHOUT ROWID;
