-- Measured roughness records (EN 15610 processing): the same table as
-- migrations/sqlite/20261217100000_roughness.sql.

CREATE TABLE roughness_records (
    seq               BIGINT GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    id                TEXT    NOT NULL UNIQUE,
    name              TEXT    NOT NULL,
    params_json       TEXT    NOT NULL,
    raw               BYTEA   NOT NULL,
    report_json       TEXT    NOT NULL,
    samples           BIGINT  NOT NULL CHECK (samples >= 3),
    dx_m              DOUBLE PRECISION NOT NULL,
    length_m          DOUBLE PRECISION NOT NULL,
    max_exceedance_db DOUBLE PRECISION,
    created_ms        BIGINT  NOT NULL
);
