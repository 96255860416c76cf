-- Calibrations of the wear coefficient: the same table as
-- migrations/sqlite/20261217200000_calibrations.sql.

CREATE TABLE calibrations (
    seq               BIGINT GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    id                TEXT    NOT NULL UNIQUE,
    name              TEXT    NOT NULL,
    request_json      TEXT    NOT NULL,
    result_json       TEXT    NOT NULL,
    coefficient       DOUBLE PRECISION NOT NULL,
    created_ms        BIGINT  NOT NULL
);
