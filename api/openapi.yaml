openapi: 3.1.0
info:
  title: railwear job service
  version: 0.1.0
  summary: Queue rail roughness growth jobs, follow their progress, read their spectra.
  description: |
    `railwear serve` queues evolution jobs in an SQLite file or in a PostgreSQL database shared
    with other `serve` nodes and `railwear worker` processes, runs them iteration by iteration
    and stores every iteration exactly once; any node answers for every job. All bodies are
    JSON. Every error is an RFC 9457 `application/problem+json` document (`Problem`). While
    the database is unreachable, any operation that needs it answers 503
    (`urn:railwear:problem:unavailable`) and `/readyz` fails; `/healthz` still answers.

    Numbers: JSON cannot carry NaN or infinity. In requests, `NaN`/`Infinity` tokens are
    malformed JSON (400) and overflowing literals such as `1e400` are out of range (422, with
    the field path). In responses, a non-finite value (for example the level of an empty
    band) is written as `null`; fields where this can happen allow `null` in their schema.

    Authentication: a service started with `--api-token` (`RAILWEAR_API_TOKEN`) needs
    `Authorization: Bearer TOKEN` on every write (POST, PUT, PATCH, DELETE); with
    `--protect-reads` also on every read except `/healthz`, `/readyz`, `/openapi.yaml`, `/`
    and `/ui/...`. A missing or wrong token is a 401 (`urn:railwear:problem:unauthorized`)
    with `WWW-Authenticate: Bearer`. Without a token the service is open, so no operation
    requires `bearerAuth` unconditionally: every non-public operation lists it as optional
    (`security: [{}, {bearerAuth: []}]`), and its `x-railwear-auth` says when the token is
    needed: `api-token` (writes: whenever the service has `--api-token`) or `protect-reads`
    (reads: only with `--protect-reads`). The public paths list no security at all.

    Limits (flags of `railwear serve`, each also a `RAILWEAR_*` variable): bodies over
    `--body-limit` (256 KiB) are a 413; a request whose response has not started within
    `--request-timeout-secs` (30 s) is a 408; a submission while `--max-queued-jobs` (100)
    jobs are queued is a 429 with `Retry-After`; `iterations` over `--max-iterations` (1000)
    and a track model over `--max-track-dofs` (2000 degrees of freedom) are 422s naming the
    field (`iterations`, `track`) and the allowed range.

    Computation on request (receptance, decay rates, job and study charts, study results) is
    bounded per request (`points` ≤ 2000; a direct-route receptance must fit a 1.5 s budget on
    its track, else a 422 naming `points` with the most that fit; a request builds a modal
    basis only for tracks up to 500 degrees of freedom (larger ones come from a job's worker on
    that track), else a 422 naming `method`; the
    decay track is fixed), runs on a compute pool of its own at a lower OS priority than the job
    workers (`--compute-slots`, `--compute-nice`), and is refused at once with 503 and
    `Retry-After` when the pool is full (`--compute-queue`, `--compute-wait-ms`); a
    computation whose client leaves is stopped. Each client address may send
    `--rate-limit-burst` (60) such requests at once, refilled at `--rate-limit-per-minute`
    (300); past that they are 429 with `Retry-After`.
  license:
    name: MIT
servers:
  - url: http://127.0.0.1:8080
tags:
  - name: jobs
  - name: results
  - name: reference
  - name: studies
    description: Systematic studies (base spec × axes × seeds) and their compared results.
  - name: optimisations
    description: The best point of 1–4 job-spec fields for an objective metric under constraints, each batch of evaluations a study.
  - name: roughness
    description: Measured roughness records (EN 15610 processing) and their spectra.
  - name: operations
  - name: dashboard
paths:
  /v1/jobs:
    post:
      tags: [jobs]
      operationId: submitJob
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Queue a job.
      description: |
        The body is a job spec (every field optional; defaults are the paper's mixed-traffic
        case). It is validated once; the normalised spec is stored and returned. With an
        `Idempotency-Key`, the same key and the same normalised spec return the existing job
        (200); the same key with another spec is a 409.

        Beyond the engine's ranges the service applies its own caps: `iterations` at most
        `--max-iterations` (default 1000) and a track model of at most `--max-track-dofs`
        degrees of freedom (default 2000; the rail, sleepers and damper bodies, growing with
        `track.bays` × `track.elements_per_bay`), each a 422 naming the field (`iterations`,
        `track`). While `--max-queued-jobs` jobs (default 100) are queued a new submission is a
        429 with `Retry-After`; an idempotent replay is still answered.
      parameters:
        - name: Idempotency-Key
          in: header
          required: false
          schema: { type: string, pattern: '^[ \t]*[!-~]{1,255}[ \t]*$', description: '1 to 255 visible ASCII characters (surrounding blanks are not part of the key).' }
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: '#/components/schemas/JobSpec' }
      responses:
        '200':
          description: The job created earlier with this Idempotency-Key and body.
          headers:
            Location:
              schema: { type: string }
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Job' }
          links:
            GetJob: { $ref: '#/components/links/GetJob' }
            CancelJob: { $ref: '#/components/links/CancelJob' }
            DeleteJob: { $ref: '#/components/links/DeleteJob' }
            ListIterations: { $ref: '#/components/links/ListIterations' }
            GetFirstIteration: { $ref: '#/components/links/GetFirstIteration' }
            GetSpectra: { $ref: '#/components/links/GetSpectra' }
            GetProfile: { $ref: '#/components/links/GetProfile' }
            GetJobDecay: { $ref: '#/components/links/GetJobDecay' }
            GetJobReceptance: { $ref: '#/components/links/GetJobReceptance' }
            GetJobChart: { $ref: '#/components/links/GetJobChart' }
            GetJobLimit: { $ref: '#/components/links/GetJobLimit' }
            GetJobNoise: { $ref: '#/components/links/GetJobNoise' }
            JobPage: { $ref: '#/components/links/JobPage' }
        '201':
          description: Queued.
          headers:
            Location:
              schema: { type: string }
              description: The job's URL.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Job' }
          links:
            GetJob: { $ref: '#/components/links/GetJob' }
            CancelJob: { $ref: '#/components/links/CancelJob' }
            DeleteJob: { $ref: '#/components/links/DeleteJob' }
            ListIterations: { $ref: '#/components/links/ListIterations' }
            GetFirstIteration: { $ref: '#/components/links/GetFirstIteration' }
            GetSpectra: { $ref: '#/components/links/GetSpectra' }
            GetProfile: { $ref: '#/components/links/GetProfile' }
            GetJobDecay: { $ref: '#/components/links/GetJobDecay' }
            GetJobReceptance: { $ref: '#/components/links/GetJobReceptance' }
            GetJobChart: { $ref: '#/components/links/GetJobChart' }
            GetJobLimit: { $ref: '#/components/links/GetJobLimit' }
            GetJobNoise: { $ref: '#/components/links/GetJobNoise' }
            JobPage: { $ref: '#/components/links/JobPage' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '408': { $ref: '#/components/responses/Timeout' }
        '409': { $ref: '#/components/responses/Problem' }
        '413': { $ref: '#/components/responses/Problem' }
        '415': { $ref: '#/components/responses/Problem' }
        '422': { $ref: '#/components/responses/Problem' }
        '503': { $ref: '#/components/responses/Busy' }
        '429': { $ref: '#/components/responses/TooManyRequests' }
    get:
      tags: [jobs]
      operationId: listJobs
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: List jobs, newest first.
      parameters:
        - name: status
          in: query
          schema: { $ref: '#/components/schemas/JobStatus' }
        - name: limit
          in: query
          schema: { type: integer, minimum: 1, maximum: 100, default: 20 }
        - name: cursor
          in: query
          description: The `next_cursor` of the previous page (opaque).
          schema: { type: string, pattern: '^[0-9]{0,18}$' }
      responses:
        '200':
          description: A page of jobs (without their specs).
          content:
            application/json:
              schema: { $ref: '#/components/schemas/JobPage' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
  /v1/jobs/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [jobs]
      operationId: getJob
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: One job with its progress and normalised spec.
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Job' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
    delete:
      tags: [jobs]
      operationId: deleteJob
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Delete a finished job and everything stored for it.
      responses:
        '204': { description: Deleted. }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
        '409': { $ref: '#/components/responses/Problem' }
  /v1/jobs/{id}/cancel:
    parameters:
      - $ref: '#/components/parameters/JobId'
    post:
      tags: [jobs]
      operationId: cancelJob
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Cancel a job.
      description: A queued job is cancelled at once (200); a running job stops before its next iteration (202).
      responses:
        '200':
          description: Cancelled (or already cancelled).
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Job' }
          links:
            JobEventsOfCancelled: { $ref: '#/components/links/JobEventsOfCancelled' }
        '202':
          description: Cancellation requested; the job stops before its next iteration.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Job' }
          links:
            JobEventsOfCancelled: { $ref: '#/components/links/JobEventsOfCancelled' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
        '409': { $ref: '#/components/responses/Problem' }
  /v1/jobs/{id}/events:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [jobs]
      operationId: jobEvents
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Live progress as Server-Sent Events.
      description: |
        One `iteration` event per stored iteration (`id` = iteration number, `data` = an
        `IterationSummary`), then one `end` event (`data` = the final `Job`, or
        `{"deleted":true}` if the job was deleted meanwhile) and the stream closes. Reconnect
        with `Last-Event-ID` to resume after that iteration. Keep-alive comments may come in
        between. Streams end when the service shuts down. The `text/event-stream` schema
        describes one event (OpenAPI 3.1: `schema` of an event stream is per event), with the
        JSON carried in `data` given by `contentMediaType` / `contentSchema`.
      parameters:
        - name: Last-Event-ID
          in: header
          schema: { type: integer, minimum: 0 }
      responses:
        '200':
          description: An event stream.
          content:
            text/event-stream:
              schema: { $ref: '#/components/schemas/JobEvent' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/jobs/{id}/iterations:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [results]
      operationId: listIterations
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Stored iterations, in order (summaries).
      parameters:
        - name: limit
          in: query
          schema: { type: integer, minimum: 1, maximum: 1000, default: 100 }
        - name: cursor
          in: query
          schema: { type: string, pattern: '^[0-9]{0,18}$' }
      responses:
        '200':
          description: A page of iteration summaries.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/IterationPage' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/jobs/{id}/iterations/{n}:
    parameters:
      - $ref: '#/components/parameters/JobId'
      - name: n
        in: path
        required: true
        schema: { type: integer, minimum: 1 }
    get:
      tags: [results]
      operationId: getIteration
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Everything the engine produced in one iteration.
      responses:
        '200':
          description: The iteration result, exactly as stored.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/IterationResult' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/jobs/{id}/spectra:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [results]
      operationId: getSpectra
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Band × iteration matrices for a heat map or waterfall chart, every series in one answer.
      description: |
        `series` holds one matrix per train and wheel asked for (`quantity=force`:
        `train=all`, or no `train` on a job of several trains, and `wheel=both` give every
        train's leading and trailing wheel); with one series its `train`, `wheel` and
        `values` are also at the top. A roughness answer carries the job's initial roughness
        (`initial_db`, iteration 0) and the ISO 3095 limit (`limit_db`). `format=csv`: one
        line per series, iteration and band (`series,train,wheel,iteration,cumulative_passes,
        wavelength_m,value,unit`; the initial roughness as series `initial` at iteration 0,
        the limit as `iso3095_limit`).
      parameters:
        - name: quantity
          in: query
          schema: { type: string, enum: [roughness, growth, force], default: roughness }
        - name: train
          in: query
          description: Train label or `all` (quantity=force; default every train).
          schema: { type: string }
        - name: wheel
          in: query
          description: Wheel of the pair, or `both` (quantity=force).
          schema: { type: string, enum: [leading, trailing, both], default: leading }
        - name: format
          in: query
          schema: { type: string, enum: [json, csv], default: json }
      responses:
        '200':
          description: The matrices.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/SpectraMatrix' }
            text/csv:
              schema: { type: string }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
        '408': { $ref: '#/components/responses/Timeout' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
  /v1/jobs/{id}/profile:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [results]
      operationId: getProfile
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: The rail profile over the result window after an iteration.
      parameters:
        - name: iteration
          in: query
          description: Iteration (default the last stored).
          schema: { type: integer, minimum: 1 }
        - name: decimate
          in: query
          description: Return every k-th sample.
          schema: { type: integer, minimum: 1, maximum: 10000, default: 1 }
      responses:
        '200':
          description: The profile.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Profile' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/studies:
    post:
      tags: [studies]
      operationId: submitStudy
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Queue a study (base job spec × axes × seeds).
      description: |
        The study is expanded into points (the axes combined as a grid or zipped, plus its
        baselines) and one ordinary job per point and seed, all in one transaction; runs with
        identical normalised specs share one job. An axis path that is not a field of the job
        spec, a value of the wrong type or out of the field's range, zero or too many runs
        (`--max-study-runs`, default 400) and duplicate axes are 422 problems naming the field
        (`axes[0].path`, `axes[0].values[3]`, …); nothing is stored then. With an
        `Idempotency-Key`, a replay returns the existing study (200).
      parameters:
        - name: Idempotency-Key
          in: header
          required: false
          schema: { type: string, pattern: '^[ \t]*[!-~]{1,255}[ \t]*$', description: '1 to 255 visible ASCII characters (surrounding blanks are not part of the key).' }
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: '#/components/schemas/StudySpec' }
            examples:
              tunings:
                summary: Two damper tunings on the lumped-mass damper, one seed, one short iteration.
                value:
                  name: lumped-mass tuning
                  base: { iterations: 1, passes_per_iteration: 1000, track: { damper: lumped_mass } }
                  axes: [ { path: track.tuning_hz, values: [800, 1000] } ]
                  seeds: 1
      responses:
        '200':
          description: The study created earlier with this Idempotency-Key and body.
          headers:
            Location:
              schema: { type: string }
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Study' }
          links:
            GetStudy: { $ref: '#/components/links/GetStudy' }
            CancelStudy: { $ref: '#/components/links/CancelStudy' }
            DeleteStudy: { $ref: '#/components/links/DeleteStudy' }
            StudyResults: { $ref: '#/components/links/StudyResults' }
            GetStudyChart: { $ref: '#/components/links/GetStudyChart' }
            StudyPage: { $ref: '#/components/links/StudyPage' }
        '201':
          description: Queued.
          headers:
            Location:
              schema: { type: string }
              description: The study's URL.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Study' }
          links:
            GetStudy: { $ref: '#/components/links/GetStudy' }
            CancelStudy: { $ref: '#/components/links/CancelStudy' }
            DeleteStudy: { $ref: '#/components/links/DeleteStudy' }
            StudyResults: { $ref: '#/components/links/StudyResults' }
            GetStudyChart: { $ref: '#/components/links/GetStudyChart' }
            StudyPage: { $ref: '#/components/links/StudyPage' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '408': { $ref: '#/components/responses/Timeout' }
        '409': { $ref: '#/components/responses/Problem' }
        '413': { $ref: '#/components/responses/Problem' }
        '415': { $ref: '#/components/responses/Problem' }
        '422': { $ref: '#/components/responses/Problem' }
        '503': { $ref: '#/components/responses/Busy' }
    get:
      tags: [studies]
      operationId: listStudies
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: List studies, newest first.
      parameters:
        - name: limit
          in: query
          schema: { type: integer, minimum: 1, maximum: 100, default: 20 }
        - name: cursor
          in: query
          description: The `next_cursor` of the previous page (opaque).
          schema: { type: string, pattern: '^[0-9]{0,18}$' }
      responses:
        '200':
          description: A page of studies (without their specs).
          content:
            application/json:
              schema: { $ref: '#/components/schemas/StudyPage' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
  /v1/studies/{id}:
    parameters:
      - $ref: '#/components/parameters/StudyId'
    get:
      tags: [studies]
      operationId: getStudy
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: One study with its jobs' counts by status and its progress over every run.
      responses:
        '200':
          description: The study.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Study' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
    delete:
      tags: [studies]
      operationId: deleteStudy
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Delete a finished study with all its jobs.
      responses:
        '204': { description: Deleted. }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
        '409': { $ref: '#/components/responses/Problem' }
  /v1/studies/{id}/cancel:
    parameters:
      - $ref: '#/components/parameters/StudyId'
    post:
      tags: [studies]
      operationId: cancelStudy
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Cancel every unfinished job of a study.
      description: Queued jobs are cancelled at once, running ones stop before their next iteration (202).
      responses:
        '202':
          description: Cancellation requested.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Study' }
          links:
            StudyEventsOfCancelled: { $ref: '#/components/links/StudyEventsOfCancelled' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/studies/{id}/events:
    parameters:
      - $ref: '#/components/parameters/StudyId'
    get:
      tags: [studies]
      operationId: studyEvents
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Live study progress as Server-Sent Events.
      description: |
        A `progress` event whenever the study's progress changed (`id` = iterations stored
        over all its jobs, `data` = `{status, progress}`), then one `end` event (`data` = the
        final `Study`, or `{"deleted":true}`) and the stream closes.
      responses:
        '200':
          description: An event stream.
          content:
            text/event-stream:
              schema: { $ref: '#/components/schemas/StudyEvent' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/studies/{id}/results:
    parameters:
      - $ref: '#/components/parameters/StudyId'
    get:
      tags: [studies]
      operationId: studyResults
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: The results table, one row per point with each metric's mean and spread over its seeds.
      description: |
        Metrics (columns): the peak growth rate and its band, the peak over the corrugation
        bands 0.063–0.016 m, the growth rate in each train's band of the undamped
        pinned–pinned wavelength, the final exceedance of the ISO 3095 limit (dB), the wheel
        passages until a band first reaches the limit (interpolated between stored
        iterations, or extrapolated at the last growth rates and flagged), and each train's
        force level in that band. For each: n, mean, standard deviation, min and max over the
        seeds, the difference from the point's baseline and whether it exceeds the seed
        spread √(sd² + sd_baseline²); the best point per metric. Runs that have not succeeded
        are listed as problems of their point. `format=csv` gives the table as CSV.
      parameters:
        - name: format
          in: query
          schema: { type: string, enum: [json, csv], default: json }
      responses:
        '200':
          description: The results.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/StudyResults' }
            text/csv:
              schema: { type: string }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '408': { $ref: '#/components/responses/Timeout' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/studies/{id}/charts/{chart}:
    parameters:
      - $ref: '#/components/parameters/StudyId'
      - name: chart
        in: path
        required: true
        description: A results column name with `.svg` (the line chart, e.g. `peak_growth_per_pass.svg`), with `.difference.svg` (the paired difference from the baseline, e.g. `peak_growth_per_pass.difference.svg`; 404 for a deterministic or band metric) or with `.heatmap.svg` (the heat map over the first two axes, e.g. `peak_growth_per_pass.heatmap.svg`; 404 for a study of one axis). A per-train column is named with the train's label (`pp_band_force_db.freight`); `days_to_limit`, `noise_day_at_fitting_dba`, `noise_day_after_dba` and `days_to_noise_plus_3_db` exist only for traffic given in trains per day.
        schema:
          type: string
          pattern: '^(peak_growth_per_pass|peak_growth_band_m|peak_corrugation_growth_per_pass|final_exceedance_db|passes_to_limit|days_to_limit|decay_rate_500_2000_db_per_m|noise_day_at_fitting_dba|noise_day_after_dba|days_to_noise_plus_3_db|(pp_band_growth_per_pass|pp_band_force_db|noise_passby_at_fitting_dba|noise_passby_after_dba)\.(freight|regional|ice|[^/]{1,50}))(\.difference|\.heatmap)?\.svg$'
    get:
      tags: [studies]
      operationId: getStudyChart
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: A metric of the study against its first axis, or over its first two axes, as SVG (what the study page shows).
      description: 'METRIC.svg: the mean over the seeds with ± 1 standard deviation bars, one curve per value of the second axis (if any), hollow where some seeds are extrapolated (a deterministic metric without bars; a band metric as the band most seeds peak in). METRIC.difference.svg: the paired difference from each point''s baseline (mean of the per-seed differences) with its 95 % Student-t interval as a bar, filled where the difference is called (the interval excludes zero), and the zero line. METRIC.heatmap.svg: one cell per point of the first two axes with its mean ± sd (`*` paired difference from the baseline called, `†` some seeds extrapolated), coloured from blue (the best mean, by the metric''s direction) to red (the worst).'
      responses:
        '200':
          description: The chart.
          content:
            image/svg+xml:
              schema: { type: string }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '408': { $ref: '#/components/responses/Timeout' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
        '404': { $ref: '#/components/responses/Problem' }
  /ui/studies/{id}:
    parameters:
      - $ref: '#/components/parameters/StudyId'
    get:
      tags: [dashboard]
      operationId: studyPage
      security: []
      summary: The dashboard page of a study (HTML shell; its script loads the data).
      responses:
        '200':
          description: The page.
          content:
            text/html:
              schema: { type: string }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/optimisations:
    post:
      tags: [optimisations]
      operationId: submitOptimisation
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Queue an optimisation (the best point of 1–4 job-spec fields under constraints).
      description: |
        A driver (any `serve` or `worker` process) runs argmin's particle swarm or Nelder–Mead
        over the variables' box; every batch of evaluations is an ordinary study of ordinary
        jobs (one per point and seed), computed by the workers of the queue. The search is
        deterministic (common random numbers over `seeds`, the swarm's own `search_seed`), so a
        driver that dies is replaced by one that replays the search and finds every finished
        batch in the store; the result equals `railwear optimise` on the same spec bit for bit
        (`docs/optimise.md`). An unknown path, empty bounds, a duplicate variable, an unknown
        metric, a constraint that names neither or both of `metric` and `field`, min above
        max, a budget over the cap (budget × seeds ≤ `--max-study-runs`) or a base spec the
        service refuses are 422 problems naming the field (`variables[0].path`,
        `constraints[1].min`, `budget`, `base.track.bays`, …); nothing is stored then. With an
        `Idempotency-Key`, a replay returns the existing optimisation (200).
      parameters:
        - name: Idempotency-Key
          in: header
          required: false
          schema: { type: string, pattern: '^[ \t]*[!-~]{1,255}[ \t]*$', description: '1 to 255 visible ASCII characters (surrounding blanks are not part of the key).' }
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: '#/components/schemas/OptimisationSpec' }
            examples:
              tuning:
                summary: The lumped-mass damper's tuning for the least peak growth, two evaluations of one short iteration.
                value:
                  name: lumped-mass tuning
                  base: { iterations: 1, passes_per_iteration: 1000, track: { damper: lumped_mass } }
                  variables: [ { path: track.tuning_hz, min: 600, max: 1200 } ]
                  objective: { metric: peak_growth_per_pass, direction: minimise }
                  seeds: 1
                  budget: 2
      responses:
        '200':
          description: The optimisation created earlier with this Idempotency-Key and body.
          headers:
            Location:
              schema: { type: string }
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Optimisation' }
          links:
            GetOptimisation: { $ref: '#/components/links/GetOptimisation' }
            CancelOptimisation: { $ref: '#/components/links/CancelOptimisation' }
            DeleteOptimisation: { $ref: '#/components/links/DeleteOptimisation' }
            OptimisationResult: { $ref: '#/components/links/OptimisationResult' }
        '201':
          description: Queued.
          headers:
            Location:
              schema: { type: string }
              description: The optimisation's URL.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Optimisation' }
          links:
            GetOptimisation: { $ref: '#/components/links/GetOptimisation' }
            CancelOptimisation: { $ref: '#/components/links/CancelOptimisation' }
            DeleteOptimisation: { $ref: '#/components/links/DeleteOptimisation' }
            OptimisationResult: { $ref: '#/components/links/OptimisationResult' }
            GetOptimisationChart: { $ref: '#/components/links/GetOptimisationChart' }
            OptimisationPage: { $ref: '#/components/links/OptimisationPage' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '408': { $ref: '#/components/responses/Timeout' }
        '409': { $ref: '#/components/responses/Problem' }
        '413': { $ref: '#/components/responses/Problem' }
        '415': { $ref: '#/components/responses/Problem' }
        '422': { $ref: '#/components/responses/Problem' }
    get:
      tags: [optimisations]
      operationId: listOptimisations
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: List optimisations, newest first (without their evaluations and specs).
      parameters:
        - name: limit
          in: query
          schema: { type: integer, minimum: 1, maximum: 100, default: 20 }
        - name: cursor
          in: query
          description: The `next_cursor` of the previous page (opaque).
          schema: { type: string, pattern: '^[0-9]{0,18}$' }
      responses:
        '200':
          description: A page of optimisations.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/OptimisationPage' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
  /v1/optimisations/{id}:
    parameters:
      - $ref: '#/components/parameters/OptimisationId'
    get:
      tags: [optimisations]
      operationId: getOptimisation
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: One optimisation with its progress, the best feasible point so far and every evaluation so far.
      responses:
        '200':
          description: The optimisation.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Optimisation' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
    delete:
      tags: [optimisations]
      operationId: deleteOptimisation
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Delete a finished optimisation with its batches (studies) and their jobs.
      responses:
        '204': { description: Deleted. }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
        '409': { $ref: '#/components/responses/Problem' }
  /v1/optimisations/{id}/cancel:
    parameters:
      - $ref: '#/components/parameters/OptimisationId'
    post:
      tags: [optimisations]
      operationId: cancelOptimisation
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Cancel an optimisation and every unfinished job of its batches.
      description: A queued optimisation ends at once; a running one ends as `cancelled` within a heartbeat (a third of `--lease-secs`), keeping the evaluations it had (202).
      responses:
        '202':
          description: Cancellation requested.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Optimisation' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/optimisations/{id}/events:
    parameters:
      - $ref: '#/components/parameters/OptimisationId'
    get:
      tags: [optimisations]
      operationId: optimisationEvents
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Live optimisation progress as Server-Sent Events.
      description: |
        A `progress` event whenever the optimisation's status, progress or best point changed
        (`id` = evaluations done, `data` = `{status, cancel_requested, progress, best}` as in
        `Optimisation`), then one `end` event (`data` = the final `Optimisation`, or
        `{"deleted":true}`) and the stream closes. Progress is re-read on every change of a
        job of its batches and at least every 2 s.
      responses:
        '200':
          description: An event stream.
          content:
            text/event-stream:
              schema: { $ref: '#/components/schemas/StudyEvent' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/optimisations/{id}/result:
    parameters:
      - $ref: '#/components/parameters/OptimisationId'
    get:
      tags: [optimisations]
      operationId: optimisationResult
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: The result as `railwear optimise` writes it (optimisation.json, or evaluations.csv with `format=csv`).
      description: Every evaluation, the best feasible point, the convergence series and the optimum's paired comparisons (baseline, equal-budget grid). While the optimisation runs, the evaluations so far assembled the same way (`stopped` is `running`).
      parameters:
        - name: format
          in: query
          schema: { type: string, enum: [json, csv], default: json }
      responses:
        '200':
          description: The result.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/OptimisationResult' }
            text/csv:
              schema: { type: string }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/optimisations/{id}/charts/{chart}:
    parameters:
      - $ref: '#/components/parameters/OptimisationId'
      - name: chart
        in: path
        required: true
        description: '`convergence.svg` (each evaluation''s objective and the best feasible so far) or `variable-I.svg` (the objective against variable I, 0-based; 404 for a variable that does not exist).'
        schema: { type: string, enum: [convergence.svg, variable-0.svg, variable-1.svg, variable-2.svg, variable-3.svg] }
    get:
      tags: [optimisations]
      operationId: getOptimisationChart
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: A chart of the optimisation so far, as SVG (what its page shows).
      responses:
        '200':
          description: The chart.
          content:
            image/svg+xml:
              schema: { type: string }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '408': { $ref: '#/components/responses/Timeout' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
        '404': { $ref: '#/components/responses/Problem' }
  /ui/optimisations/{id}:
    parameters:
      - $ref: '#/components/parameters/OptimisationId'
    get:
      tags: [dashboard]
      operationId: optimisationPage
      security: []
      summary: The dashboard page of an optimisation (HTML shell; its script loads the data).
      responses:
        '200':
          description: The page.
          content:
            text/html:
              schema: { type: string }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/decay:
    get:
      tags: [results]
      operationId: getDecay
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Vertical track decay rate per one-third-octave band of a canonical track.
      description: |
        EN 15461 summation DR = 10·log10(e) / Σₙ |A(xₙ)/A(x₀)|² Δxₙ over the transfer
        receptances of every rail node from a mid-span excitation, 100–5000 Hz, on a 100-bay
        (60 m) track with 16 elements per bay (`docs/decay.md`); the same JSON as `railwear
        decay`. Computed once per track and options and cached.
      parameters:
        - name: pads
          in: query
          schema: { type: string, enum: [soft, stiff], default: soft }
        - name: damper
          in: query
          schema: { type: string, enum: [none, lumped_mass, discrete_beam, continuous_beam, two_frequency], default: none }
        - name: tuning_hz
          in: query
          description: Tuning of a single-frequency damper, Hz (100 to 5000).
          schema: { type: number, minimum: 100, maximum: 5000 }
        - name: clip_length_m
          in: query
          description: Length of rail a lumped or two-frequency absorber is clipped over, m (0 to the 0.6 m sleeper spacing; 0 puts it on one rail node; default 0.3, `docs/model.md` §2.2).
          schema: { type: number, minimum: 0, maximum: 0.6, default: 0.3 }
        - name: rail_damping
          in: query
          schema: { type: string, enum: [stiffness_proportional, hysteretic], default: hysteretic }
        - name: loss_factor
          in: query
          description: The constant rail loss factor of `rail_damping=hysteretic` (0 to 1, default 0.02).
          schema: { type: number, minimum: 0, maximum: 1 }
        - name: positions
          in: query
          description: Response positions summed — every rail node (`dense`) or the 29 positions of EN 15461 (`en15461`, those within the decay track's reach).
          schema: { type: string, enum: [dense, en15461], default: dense }
      responses:
        '200':
          description: The decay rates.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/DecayReport' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
        '408': { $ref: '#/components/responses/Timeout' }
        '422': { $ref: '#/components/responses/Problem' }
  /v1/jobs/{id}/decay:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [results]
      operationId: getJobDecay
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: The decay rate of a job's own track (its pads, supports, damper and tuning).
      parameters:
        - name: rail_damping
          in: query
          schema: { type: string, enum: [stiffness_proportional, hysteretic], default: hysteretic }
        - name: loss_factor
          in: query
          description: The constant rail loss factor of `rail_damping=hysteretic` (0 to 1; default the job's own `track.rail.loss_factor`).
          schema: { type: number, minimum: 0, maximum: 1 }
        - name: positions
          in: query
          schema: { type: string, enum: [dense, en15461], default: dense }
      responses:
        '200':
          description: The decay rates.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/DecayReport' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
        '404': { $ref: '#/components/responses/Problem' }
        '408': { $ref: '#/components/responses/Timeout' }
        '422': { $ref: '#/components/responses/Problem' }
  /v1/receptance:
    get:
      tags: [reference]
      operationId: getReceptance
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Point receptances of the canonical track (same JSON as `railwear receptance`).
      parameters:
        - name: pads
          in: query
          schema: { type: string, enum: [soft, stiff], default: soft }
        - name: damper
          in: query
          schema: { type: string, enum: [none, lumped_mass, discrete_beam, continuous_beam, two_frequency], default: none }
        - name: tuning_hz
          in: query
          description: Tuning of a single-frequency damper, Hz (100 to 5000; as `GET /v1/decay`).
          schema: { type: number, minimum: 100, maximum: 5000 }
        - name: clip_length_m
          in: query
          description: Length of rail a lumped or two-frequency absorber is clipped over, m (0 to the 0.6 m sleeper spacing; 0 puts it on one rail node; default 0.3).
          schema: { type: number, minimum: 0, maximum: 0.6, default: 0.3 }
        - name: method
          in: query
          schema: { type: string, enum: [direct, modal], default: direct }
        - name: from
          in: query
          description: Lowest frequency, Hz (finite, > 0).
          schema: { type: number, default: 50 }
        - name: to
          in: query
          description: Highest frequency, Hz (finite, > from, ≤ 20000).
          schema: { type: number, default: 5000 }
        - name: points
          in: query
          description: Number of log-spaced frequencies (at most 2000 on the service, which bounds the cost of one request; the command line computes more).
          schema: { type: integer, minimum: 1, maximum: 2000, default: 400 }
      responses:
        '200':
          description: The receptance report.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Receptance' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
        '408': { $ref: '#/components/responses/Timeout' }
        '422': { $ref: '#/components/responses/Problem' }
  /v1/reference/roughness-limit:
    get:
      tags: [reference]
      operationId: getRoughnessLimit
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: The ISO 3095:2013 rail roughness limit.
      responses:
        '200':
          description: The limit spectrum.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/RoughnessLimit' }
        '401': { $ref: '#/components/responses/Unauthorized' }
  /v1/roughness:
    post:
      tags: [roughness]
      operationId: submitRoughness
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Upload a measured roughness record; it is processed (EN 15610) and stored.
      description: |
        The body is the record as text (CSV or TSV): optional `#` comment lines, a header of
        two columns naming their units (`distance_m,displacement_um`, `x [mm]; z [µm]`,
        `x (mm)<TAB>z (nm)`; distance in m or mm, displacement in m, mm, um/µm or nm), then
        one sample per line with a constant step (±10 %). At most 8 MiB of record (a 100 m
        record every 0.5 mm is about 4 MB); this route accepts bodies up to 16 MiB so that a
        record a little over the limit is a 422 naming the line where the limit is crossed.
        The processing chain (spike/pit removal, Gaussian pre-filter, optional curvature
        processing, one-third-octave spectrum energy-averaged over 50 %-overlapping segments)
        is described in `docs/measured.md`; its parameters are stored with the record. A bad
        file (missing or wrong units, a non-number, non-increasing distance, a gap, an
        irregular step, too short for the longest band asked for, too large) is a 422 problem
        with `line` and `column`; nothing is stored then.
      parameters:
        - name: name
          in: query
          schema: { type: string, maxLength: 200 }
        - name: curvature
          in: query
          description: Apply the curvature processing (wheel envelope).
          schema: { type: boolean, default: false }
        - name: wheel_radius_m
          in: query
          schema: { type: number, minimum: 0.2, maximum: 1.0, default: 0.46 }
        - name: longest_band_m
          in: query
          description: |
            Nominal centre of the longest band to estimate: one of the 20 one-third-octave
            centres 0.25, 0.2, 0.16, 0.125, 0.1, 0.08, 0.063, 0.05, 0.04, 0.0315, 0.025, 0.02,
            0.016, 0.0125, 0.01, 0.008, 0.0063, 0.005, 0.004, 0.00315 m (within 0.1 %). The
            record must be at least 16 of its wavelengths plus 1.5 × `cutoff_m` long.
          schema:
            default: 0.25
            oneOf:
              - { type: number, minimum: 0.24975000000000003, maximum: 0.25025 }
              - { type: number, minimum: 0.19980000000000003, maximum: 0.2002 }
              - { type: number, minimum: 0.15984000000000004, maximum: 0.16016 }
              - { type: number, minimum: 0.12487500000000001, maximum: 0.125125 }
              - { type: number, minimum: 0.09990000000000002, maximum: 0.1001 }
              - { type: number, minimum: 0.07992000000000002, maximum: 0.08008 }
              - { type: number, minimum: 0.062937, maximum: 0.063063 }
              - { type: number, minimum: 0.04995000000000001, maximum: 0.05005 }
              - { type: number, minimum: 0.03996000000000001, maximum: 0.04004 }
              - { type: number, minimum: 0.0314685, maximum: 0.0315315 }
              - { type: number, minimum: 0.024975000000000004, maximum: 0.025025 }
              - { type: number, minimum: 0.019980000000000005, maximum: 0.02002 }
              - { type: number, minimum: 0.015984, maximum: 0.016016 }
              - { type: number, minimum: 0.012487500000000002, maximum: 0.0125125 }
              - { type: number, minimum: 0.009990000000000002, maximum: 0.01001 }
              - { type: number, minimum: 0.007992, maximum: 0.008008 }
              - { type: number, minimum: 0.006293700000000001, maximum: 0.0063063 }
              - { type: number, minimum: 0.004995000000000001, maximum: 0.005005 }
              - { type: number, minimum: 0.003996, maximum: 0.004004 }
              - { type: number, minimum: 0.0031468500000000005, maximum: 0.00315315 }
        - name: cutoff_m
          in: query
          description: Cut-off of the Gaussian long-wavelength pre-filter.
          schema: { type: number, minimum: 0.5, maximum: 5.0, default: 1.0 }
        - name: spike_removal
          in: query
          schema: { type: boolean, default: true }
      requestBody:
        required: true
        content:
          text/csv:
            schema: { $ref: '#/components/schemas/RoughnessFile' }
          text/tab-separated-values:
            schema: { $ref: '#/components/schemas/RoughnessFile' }
          text/plain:
            schema: { $ref: '#/components/schemas/RoughnessFile' }
      responses:
        '201':
          description: Processed and stored.
          headers:
            Location:
              schema: { type: string }
              description: The record's URL.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/RoughnessRecord' }
          links:
            GetRoughness: { $ref: '#/components/links/GetRoughness' }
            DeleteRoughness: { $ref: '#/components/links/DeleteRoughness' }
            GetRoughnessChart: { $ref: '#/components/links/GetRoughnessChart' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '408': { $ref: '#/components/responses/Timeout' }
        '413': { $ref: '#/components/responses/Problem' }
        '422': { $ref: '#/components/responses/Problem' }
        '503': { $ref: '#/components/responses/Busy' }
    get:
      tags: [roughness]
      operationId: listRoughness
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: List stored roughness records, newest first (without their reports).
      parameters:
        - name: limit
          in: query
          schema: { type: integer, minimum: 1, maximum: 100, default: 20 }
        - name: cursor
          in: query
          description: The `next_cursor` of the previous page (opaque).
          schema: { type: string, pattern: '^[0-9]{0,18}$' }
      responses:
        '200':
          description: A page of records.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/RoughnessRecordPage' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
  /v1/roughness/{id}:
    parameters:
      - $ref: '#/components/parameters/RoughnessId'
    get:
      tags: [roughness]
      operationId: getRoughness
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: One record with its report (parameters, spike removal, spectrum, limit), or its spectrum as CSV.
      parameters:
        - name: format
          in: query
          schema: { type: string, enum: [json, csv], default: json }
      responses:
        '200':
          description: The record (JSON) or `wavelength_m,level_db,iso3095_limit_db,exceedance_db` (CSV).
          content:
            application/json:
              schema: { $ref: '#/components/schemas/RoughnessRecord' }
            text/csv:
              schema: { type: string }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
    delete:
      tags: [roughness]
      operationId: deleteRoughness
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Delete a record (jobs that started from it keep their copy of its data).
      responses:
        '204':
          description: Deleted.
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/roughness/{id}/chart.svg:
    parameters:
      - $ref: '#/components/parameters/RoughnessId'
    get:
      tags: [roughness]
      operationId: getRoughnessChart
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: The record's spectrum against the ISO 3095 limit.
      responses:
        '200':
          description: The chart.
          content:
            image/svg+xml:
              schema: { type: string }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/calibrations:
    post:
      tags: [roughness]
      operationId: submitCalibration
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Fit the wear coefficient K to two stored records of one site and the traffic between them.
      description: |
        The engine predicts the growth between the records (one wear step of all the passages
        between them, starting from the `before` record) and K is fitted by least squares in dB
        over the corrugation bands 0.063–0.016 m (docs/measured.md). Computed on request on the
        admission-controlled pool (seconds). Bad input (an unknown record, records processed
        differently, both or neither of `between.wheel_passages` and `between.days`, days
        without trains per day in the spec) is a 422 naming the field, with nothing stored.
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: '#/components/schemas/CalibrationRequest' }
      responses:
        '201':
          description: Fitted and stored.
          headers:
            Location:
              schema: { type: string }
              description: The calibration's URL.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Calibration' }
          links:
            GetCalibration: { $ref: '#/components/links/GetCalibration' }
            DeleteCalibration: { $ref: '#/components/links/DeleteCalibration' }
            GetCalibrationChart: { $ref: '#/components/links/GetCalibrationChart' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '408': { $ref: '#/components/responses/Timeout' }
        '415': { $ref: '#/components/responses/Problem' }
        '422': { $ref: '#/components/responses/Problem' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
    get:
      tags: [roughness]
      operationId: listCalibrations
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: List stored calibrations, newest first.
      parameters:
        - name: limit
          in: query
          schema: { type: integer, minimum: 1, maximum: 100, default: 20 }
        - name: cursor
          in: query
          description: The `next_cursor` of the previous page (opaque).
          schema: { type: string, pattern: '^[0-9]{0,18}$' }
      responses:
        '200':
          description: A page of calibrations.
          content:
            application/json:
              schema:
                type: object
                required: [items, next_cursor]
                properties:
                  items: { type: array, items: { $ref: '#/components/schemas/Calibration' } }
                  next_cursor: { type: [string, 'null'] }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
  /v1/calibrations/{id}:
    parameters:
      - $ref: '#/components/parameters/CalibrationId'
    get:
      tags: [roughness]
      operationId: getCalibration
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: One calibration with its fit.
      responses:
        '200':
          description: The calibration.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Calibration' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
    delete:
      tags: [roughness]
      operationId: deleteCalibration
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: api-token
      summary: Delete a calibration (jobs that used it keep its K in their spec).
      responses:
        '204':
          description: Deleted.
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/calibrations/{id}/chart.svg:
    parameters:
      - $ref: '#/components/parameters/CalibrationId'
    get:
      tags: [roughness]
      operationId: getCalibrationChart
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Measured and predicted growth per fitted band.
      responses:
        '200':
          description: The chart.
          content:
            image/svg+xml:
              schema: { type: string }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
  /v1/jobs/{id}/limit:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [results]
      operationId: getJobLimit
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: When the job's rail reaches the ISO 3095 limit, in wheel passages and (with traffic per day) days.
      description: |
        From the stored iterations: the first band to reach the limit, interpolated between
        iterations, or (none yet) extrapolated at the last growth rates (`extrapolated`).
        `days_to_limit` is `passes_to_limit` ÷ `wheel_passages_per_day`, known when the job's
        traffic entries give `trains_per_day`.
      responses:
        '200':
          description: The limit crossing.
          content:
            application/json:
              schema:
                type: object
                required: [job_id, iterations_stored, passes_to_limit, extrapolated, wheel_passages_per_day, days_to_limit, band_m]
                properties:
                  job_id: { type: string }
                  iterations_stored: { type: integer, minimum: 0 }
                  passes_to_limit: { type: [number, 'null'], description: Wheel passages until a band first reaches the limit (null while no band grows). }
                  extrapolated: { type: boolean }
                  wheel_passages_per_day: { type: [number, 'null'] }
                  days_to_limit: { type: [number, 'null'] }
                  band_m: { type: [number, 'null'], description: Nominal wavelength of the band that gets there first, m. }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
        '408': { $ref: '#/components/responses/Timeout' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
  /v1/jobs/{id}/noise:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [results]
      operationId: getJobNoise
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Rolling noise of the job's rail over its history, and when it has risen by a margin.
      description: |
        A TWINS-type rolling-noise model (docs/noise.md) on the job's own track and traffic:
        for the initial roughness (iteration 0) and every stored iteration, per train the sound
        power per wheel–rail contact of the rail and the sleepers per one-third-octave band
        (100–5000 Hz; null where the roughness spectrum does not reach the band's wavelength
        V/f), the A-weighted pass-by level at 7.5 m, and — when the traffic gives trains per
        day — each train's and the mix's equivalent level over 24 h. The wheel's own radiation
        is not modelled (`wheel_component` says so). Computed on request from the stored
        spectra; the track's decay rate and contact response are computed once per track and
        cached. `rise` is the first rise of the mix's day level (or, without trains per day,
        the first train's pass-by level) by `margin_db` over iteration 0, interpolated linearly
        in dB between iterations (no extrapolation: null until it happens);
        `days_until_noise_rises_by_3_db` is the same for 3 dB, whatever `margin_db`.
        A level of no sound at all (0 trains a day) is −300 dB, never null: null means not
        known (no trains per day in the traffic).
      parameters:
        - name: margin_db
          in: query
          description: The rise looked for, dB (0.1 to 30).
          schema: { type: number, minimum: 0.1, maximum: 30, default: 3 }
      responses:
        '200':
          description: The noise history.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/JobNoise' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '404': { $ref: '#/components/responses/Problem' }
        '408': { $ref: '#/components/responses/Timeout' }
        '422': { $ref: '#/components/responses/Problem' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
  /v1/jobs/{id}/receptance:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [results]
      operationId: getJobReceptance
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: Point receptances of the job's own track (its spec may change any track parameter).
      description: |
        Above the sleeper nearest the middle of the rail and at the neighbouring mid-span,
        computed once per job and query and cached. The pinned–pinned antiresonance is searched
        between 500 and 1400 Hz (docs/model.md §3) and is `null` when that range holds none (for
        example with much shorter bays).
      parameters:
        - name: method
          in: query
          description: The route; unset, the direct route where it fits the per-request budget on this track, otherwise the modal route (the answer's `method` says which).
          schema: { type: string, enum: [direct, modal] }
        - name: from
          in: query
          description: Lowest frequency, Hz (finite, > 0).
          schema: { type: number, default: 50 }
        - name: to
          in: query
          description: Highest frequency, Hz (finite, > from, ≤ 20000).
          schema: { type: number, default: 5000 }
        - name: points
          in: query
          description: Number of log-spaced frequencies (at most 2000 on the service, which bounds the cost of one request; the command line computes more).
          schema: { type: integer, minimum: 1, maximum: 2000, default: 400 }
      responses:
        '200':
          description: The receptances.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/TrackReceptance' }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
        '408': { $ref: '#/components/responses/Timeout' }
        '404': { $ref: '#/components/responses/Problem' }
        '422': { $ref: '#/components/responses/Problem' }
  /v1/jobs/{id}/charts/{chart}:
    parameters:
      - $ref: '#/components/parameters/JobId'
      - name: chart
        in: path
        required: true
        schema: { type: string, enum: [roughness.svg, growth.svg, force.svg, receptance.svg, decay.svg, noise.svg] }
    get:
      tags: [results]
      operationId: getJobChart
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      summary: A chart of the job as SVG (what the dashboard shows).
      description: |
        `roughness.svg`: band levels (dB re 1 µm) of the initial profile and of up to 8 stored
        iterations, with the ISO 3095 limit. `growth.svg`: growth rates of the same iterations
        (10⁻⁶ per wheel passage). `force.svg`: contact-force band levels (dB re 1 N) of each
        train's two wheels in the last iteration. `receptance.svg`: the job track's point
        receptance (dB re 1 m/N), 50 Hz–5 kHz, pinned–pinned frequency marked. `decay.svg`:
        the job track's decay rate per band (dB/m) with the model's stiffness-proportional rail
        damping and with a constant rail loss factor of 0.02. `noise.svg`: the track component
        of rolling noise (rail + sleepers, sound power per wheel–rail contact per band, dB re
        1 pW) of each train at iteration 0 and at the last stored iteration, with the pass-by
        levels (`GET /v1/jobs/{id}/noise`). Wavelength axes are logarithmic (one-third-octave
        bands).
      responses:
        '200':
          description: The chart.
          content:
            image/svg+xml:
              schema: { type: string }
        '400': { $ref: '#/components/responses/Problem' }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '408': { $ref: '#/components/responses/Timeout' }
        '429': { $ref: '#/components/responses/RateLimited' }
        '503': { $ref: '#/components/responses/Busy' }
        '404': { $ref: '#/components/responses/Problem' }
  /:
    get:
      tags: [dashboard]
      operationId: dashboard
      security: []
      summary: The dashboard (job list and submit form). Public; carries no job data.
      responses:
        '200':
          description: HTML page.
          content:
            text/html:
              schema: { type: string }
  /ui/jobs/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [dashboard]
      operationId: dashboardJob
      security: []
      summary: The dashboard's job page (live progress and charts). Public; the page loads the job through the API.
      responses:
        '200':
          description: HTML page.
          content:
            text/html:
              schema: { type: string }
        '404': { $ref: '#/components/responses/Problem' }
  /ui/roughness:
    get:
      tags: [dashboard]
      operationId: roughnessPage
      security: []
      summary: The dashboard's measured roughness page (upload records, calibrate wear to two of them). Public; the page loads the records through the API.
      responses:
        '200':
          description: HTML page.
          content:
            text/html:
              schema: { type: string }
  /ui/app.js:
    get:
      tags: [dashboard]
      operationId: dashboardScript
      security: []
      summary: The dashboard's script.
      responses:
        '200':
          description: JavaScript.
          content:
            text/javascript:
              schema: { type: string }
  /ui/style.css:
    get:
      tags: [dashboard]
      operationId: dashboardStyle
      security: []
      summary: The dashboard's stylesheet.
      responses:
        '200':
          description: CSS.
          content:
            text/css:
              schema: { type: string }
  /ui/defaults.json:
    get:
      tags: [dashboard]
      operationId: dashboardDefaults
      security: []
      summary: The default job spec (the form's initial values).
      responses:
        '200':
          description: A job spec with every field filled in.
          content:
            application/json:
              schema: { type: object }
  /ui/labels.json:
    get:
      tags: [dashboard]
      operationId: dashboardLabels
      security: []
      summary: The names and units the dashboard shows for the study metrics and the job-spec fields.
      description: |
        One table, the one the study and optimisation charts title their axes from: `metrics`
        by name (`label`, `unit`, the `display_unit` shown and the `scale` it is shown with,
        value shown = value × scale; `per_train`, `needs_days`) and `fields` by spec path (`label`, `unit`, `numeric`:
        whether a study axis may give a range of it or an optimisation vary it).
      responses:
        '200':
          description: The labels.
          content:
            application/json:
              schema:
                type: object
                required: [metrics, fields]
                properties:
                  metrics:
                    type: object
                    additionalProperties:
                      type: object
                      required: [label, unit, display_unit, scale, per_train, needs_days]
                      properties:
                        label: { type: string }
                        unit: { type: string }
                        display_unit: { type: string }
                        scale: { type: number }
                        per_train: { type: boolean, description: 'Its columns are per train (`NAME.TRAIN`).' }
                        needs_days: { type: boolean, description: 'Only with trains per day in the traffic.' }
                  fields:
                    type: object
                    additionalProperties:
                      type: object
                      required: [label, unit, numeric]
                      properties:
                        label: { type: string }
                        unit: { type: string }
                        numeric: { type: boolean }
  /healthz:
    get:
      tags: [operations]
      operationId: healthz
      security: []
      summary: The process is alive.
      responses:
        '200':
          description: Alive.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Health' }
  /readyz:
    get:
      tags: [operations]
      operationId: readyz
      security: []
      summary: The store answers and every worker runs.
      responses:
        '200':
          description: Ready.
          content:
            application/json:
              schema: { $ref: '#/components/schemas/Health' }
        '503': { $ref: '#/components/responses/Problem' }
  /openapi.yaml:
    get:
      tags: [operations]
      operationId: openapi
      security: []
      summary: This document.
      responses:
        '200':
          description: OpenAPI 3.1 (YAML), byte for byte the repository's `api/openapi.yaml`.
          content:
            application/yaml:
              schema:
                type: object
                description: The parsed document (a YAML mapping).
                required: [openapi, info, paths, components]
                properties:
                  openapi: { type: string, enum: [3.1.0] }
                  info: { type: object, required: [title, version] }
                  servers: { type: array, items: { type: object } }
                  tags: { type: array, items: { type: object } }
                  paths: { type: object }
                  components: { type: object }
  /metrics:
    get:
      tags: [operations]
      operationId: metrics
      summary: Prometheus metrics (text exposition format 0.0.4).
      description: |
        Jobs by status, queue depth and stored iterations (read from the store at scrape
        time); the iteration compute-time histogram; lease losses; HTTP requests and latency
        by method, matched route template (`unmatched` for unknown paths) and status. With
        `--metrics-bind ADDR` this is served on that separate listener only (without
        authentication) and the main listener answers 404; on the main listener it follows
        `--protect-reads`.
      security: [ {}, { bearerAuth: [] } ]
      x-railwear-auth: protect-reads
      responses:
        '200':
          description: The exposition.
          content:
            text/plain:
              schema: { type: string }
        '401': { $ref: '#/components/responses/Unauthorized' }
        '503': { $ref: '#/components/responses/Problem' }
components:
  securitySchemes:
    bearerAuth:
      type: http
      scheme: bearer
      description: The token of `railwear serve --api-token` (RAILWEAR_API_TOKEN).
  parameters:
    JobId:
      name: id
      in: path
      required: true
      schema: { type: string }
    StudyId:
      name: id
      in: path
      required: true
      schema: { type: string }
    OptimisationId:
      name: id
      in: path
      required: true
      schema: { type: string }
    RoughnessId:
      name: id
      in: path
      required: true
      schema: { type: string }
    CalibrationId:
      name: id
      in: path
      required: true
      schema: { type: string }
  responses:
    Problem:
      description: An RFC 9457 problem.
      content:
        application/problem+json:
          schema: { $ref: '#/components/schemas/Problem' }
    Unauthorized:
      description: The token is missing or wrong (`urn:railwear:problem:unauthorized`).
      headers:
        WWW-Authenticate:
          schema: { type: string }
          description: '`Bearer realm="railwear"`.'
      content:
        application/problem+json:
          schema: { $ref: '#/components/schemas/Problem' }
    Timeout:
      description: |
        The response did not start within `--request-timeout-secs` (default 30 s;
        `urn:railwear:problem:timeout`): a stalled request body. Computation on request is
        bounded well below it (about a second; a full compute pool is a 503 at once), and a
        computation whose request timed out is stopped.
      content:
        application/problem+json:
          schema: { $ref: '#/components/schemas/Problem' }
    RateLimited:
      description: |
        This client (its address) sent more costly requests — those computed on request:
        receptance, decay, charts, study results — than `--rate-limit-burst` (60) at once and
        `--rate-limit-per-minute` (300) sustained (`urn:railwear:problem:too-many-requests`).
        Requests with the service's API token are not limited.
      headers:
        Retry-After:
          schema: { type: integer, minimum: 1 }
          description: Seconds until this client may send the next costly request.
      content:
        application/problem+json:
          schema: { $ref: '#/components/schemas/Problem' }
    Busy:
      description: |
        Every slot of the on-demand compute pool is taken and the request waited
        `--compute-wait-ms` (500 ms) for one, or `--compute-queue` (4) requests already wait
        (`urn:railwear:problem:busy`); the database being unreachable is also a 503
        (`urn:railwear:problem:unavailable`). Retry after `Retry-After` seconds.
      headers:
        Retry-After:
          schema: { type: integer, minimum: 1 }
          description: Seconds to wait before retrying.
      content:
        application/problem+json:
          schema: { $ref: '#/components/schemas/Problem' }
    TooManyRequests:
      description: The queue is full (`urn:railwear:problem:too-many-requests`).
      headers:
        Retry-After:
          schema: { type: integer, minimum: 1 }
          description: Seconds to wait before retrying.
      content:
        application/problem+json:
          schema: { $ref: '#/components/schemas/Problem' }
  links:
    # The stateful phase of a contract test (and a client) follows these from a created
    # resource to every operation on it.
    GetJob:
      operationId: getJob
      description: The job just created.
      parameters:
        id: '$response.body#/id'
    CancelJob:
      operationId: cancelJob
      description: Cancel it.
      parameters:
        id: '$response.body#/id'
    DeleteJob:
      operationId: deleteJob
      description: Delete it (a 409 until it has finished).
      parameters:
        id: '$response.body#/id'
    ListIterations:
      operationId: listIterations
      description: Its stored iterations.
      parameters:
        id: '$response.body#/id'
    GetFirstIteration:
      operationId: getIteration
      description: Its first iteration (a 404 until it is stored).
      parameters:
        id: '$response.body#/id'
        n: 1
    GetSpectra:
      operationId: getSpectra
      description: Its spectra.
      parameters:
        id: '$response.body#/id'
    GetProfile:
      operationId: getProfile
      description: Its window profile.
      parameters:
        id: '$response.body#/id'
    GetJobDecay:
      operationId: getJobDecay
      description: Its track's decay rate.
      parameters:
        id: '$response.body#/id'
    GetJobReceptance:
      operationId: getJobReceptance
      description: Its track's receptance.
      parameters:
        id: '$response.body#/id'
    GetJobChart:
      operationId: getJobChart
      description: Its growth chart.
      parameters:
        id: '$response.body#/id'
        chart: growth.svg
    GetJobLimit:
      operationId: getJobLimit
      description: Its passages to the roughness limit.
      parameters:
        id: '$response.body#/id'
    GetJobNoise:
      operationId: getJobNoise
      description: Its rolling-noise history.
      parameters:
        id: '$response.body#/id'
    JobPage:
      operationId: dashboardJob
      description: Its dashboard page.
      parameters:
        id: '$response.body#/id'
    JobEventsOfCancelled:
      operationId: jobEvents
      description: The events of the cancelled job (they end once it has stopped).
      parameters:
        id: '$response.body#/id'
    GetStudy:
      operationId: getStudy
      description: The study just created.
      parameters:
        id: '$response.body#/id'
    CancelStudy:
      operationId: cancelStudy
      description: Cancel it.
      parameters:
        id: '$response.body#/id'
    DeleteStudy:
      operationId: deleteStudy
      description: Delete it (a 409 until its jobs have finished).
      parameters:
        id: '$response.body#/id'
    StudyResults:
      operationId: studyResults
      description: Its results so far.
      parameters:
        id: '$response.body#/id'
    GetStudyChart:
      operationId: getStudyChart
      description: Its peak growth chart.
      parameters:
        id: '$response.body#/id'
        chart: peak_growth_per_pass.svg
    StudyPage:
      operationId: studyPage
      description: Its dashboard page.
      parameters:
        id: '$response.body#/id'
    GetOptimisation:
      operationId: getOptimisation
      description: The optimisation just created.
      parameters:
        id: '$response.body#/id'
    DeleteOptimisation:
      operationId: deleteOptimisation
      description: Delete it with its batch studies (a 409 until it has finished).
      parameters:
        id: '$response.body#/id'
    CancelOptimisation:
      operationId: cancelOptimisation
      description: Cancel it.
      parameters:
        id: '$response.body#/id'
    OptimisationResult:
      operationId: optimisationResult
      description: Its result so far.
      parameters:
        id: '$response.body#/id'
    GetOptimisationChart:
      operationId: getOptimisationChart
      description: Its convergence chart.
      parameters:
        id: '$response.body#/id'
        chart: convergence.svg
    OptimisationPage:
      operationId: optimisationPage
      description: Its dashboard page.
      parameters:
        id: '$response.body#/id'
    StudyEventsOfCancelled:
      operationId: studyEvents
      description: The events of the cancelled study (they end once its jobs have stopped).
      parameters:
        id: '$response.body#/id'
    GetRoughness:
      operationId: getRoughness
      description: The record just stored.
      parameters:
        id: '$response.body#/id'
    DeleteRoughness:
      operationId: deleteRoughness
      description: Delete it.
      parameters:
        id: '$response.body#/id'
    GetRoughnessChart:
      operationId: getRoughnessChart
      description: Its chart.
      parameters:
        id: '$response.body#/id'
    GetCalibration:
      operationId: getCalibration
      description: The calibration just stored.
      parameters:
        id: '$response.body#/id'
    DeleteCalibration:
      operationId: deleteCalibration
      description: Delete it.
      parameters:
        id: '$response.body#/id'
    GetCalibrationChart:
      operationId: getCalibrationChart
      description: Its chart.
      parameters:
        id: '$response.body#/id'
  schemas:
    JobNoise:
      type: object
      additionalProperties: false
      required: [job_id, iterations_stored, wheel_component, receiver_distance_m, period_s, band_centre_hz, decay_rate_db_per_m, iterations, rise, days_until_noise_rises_by_3_db]
      properties:
        job_id: { type: string }
        iterations_stored: { type: integer, minimum: 0 }
        wheel_component: { type: string, description: What the wheel component is (not modelled). }
        receiver_distance_m: { type: number, description: Pass-by receiver distance from the track centre line, m. }
        period_s: { type: number, description: Averaging period of the day levels, s. }
        band_centre_hz: { type: array, items: { type: number }, minItems: 18, maxItems: 18, description: Nominal one-third-octave centres, Hz (100 … 5000). }
        decay_rate_db_per_m: { type: array, items: { type: number }, minItems: 18, maxItems: 18 }
        iterations:
          type: array
          description: Iteration 0 (the initial roughness) and every stored iteration.
          items:
            type: object
            additionalProperties: false
            required: [iteration, cumulative_passes, day_level_dba, rail_day_level_dba, sleeper_day_level_dba, trains]
            properties:
              iteration: { type: integer, minimum: 0 }
              cumulative_passes: { type: number, minimum: 0 }
              day_level_dba: { type: [number, 'null'], description: 'L_Aeq,24h of the mix at the receiver, rail + sleepers, dB(A) (null without trains per day).' }
              rail_day_level_dba: { type: [number, 'null'] }
              sleeper_day_level_dba: { type: [number, 'null'] }
              trains:
                type: array
                items:
                  type: object
                  additionalProperties: false
                  required: [label, rail_power_db, sleeper_power_db, total_power_db, rail_passby_dba, sleeper_passby_dba, passby_dba, day_level_dba]
                  properties:
                    label: { type: string }
                    rail_power_db: { type: array, items: { type: [number, 'null'] }, minItems: 18, maxItems: 18, description: Rail sound power per contact, dB re 1 pW, per band. }
                    sleeper_power_db: { type: array, items: { type: [number, 'null'] }, minItems: 18, maxItems: 18 }
                    total_power_db: { type: array, items: { type: [number, 'null'] }, minItems: 18, maxItems: 18 }
                    rail_passby_dba: { type: number }
                    sleeper_passby_dba: { type: number }
                    passby_dba: { type: number, description: 'L_pAeq,Tp at the receiver, rail + sleepers, dB(A).' }
                    day_level_dba: { type: [number, 'null'] }
        rise:
          type: object
          additionalProperties: false
          required: [margin_db, level, passes, wheel_passages_per_day, days]
          properties:
            margin_db: { type: number }
            level: { type: string, enum: [day_level_dba, passby_dba] }
            passes: { type: [number, 'null'], description: Wheel passages until the rise (null until it happens). }
            wheel_passages_per_day: { type: [number, 'null'] }
            days: { type: [number, 'null'] }
        days_until_noise_rises_by_3_db: { type: [number, 'null'] }
    DecayReport:
      type: object
      required: [damper, method, rail_loss_factor, rail_loss_reference_hz, bays, elements_per_bay, clip_length_m, track_length_m, excitation_x_m, summed_distance_m, frequencies_per_band, positions, positions_used, band_centre_hz, decay_rate_db_per_m, mean_500_2000_db_per_m, harmonic_mean_500_2000_db_per_m, validity_limit_hz, beyond_validity]
      properties:
        damper: { type: string }
        method: { type: string, enum: [stiffness_proportional, hysteretic], description: The rail damping model of the solve. }
        rail_loss_factor: { type: number, minimum: 0 }
        rail_loss_reference_hz: { type: [number, 'null'] }
        bays: { type: integer, minimum: 1 }
        elements_per_bay: { type: integer, minimum: 1 }
        clip_length_m: { type: number, minimum: 0, description: 'Length of rail a lumped or two-frequency absorber is clipped over, m (0 on one rail node).' }
        track_length_m: { type: number, minimum: 0 }
        excitation_x_m: { type: number, minimum: 0 }
        summed_distance_m: { type: number, minimum: 0 }
        frequencies_per_band: { type: integer, minimum: 1 }
        positions: { type: string, enum: [dense, en15461], description: 'Response positions summed: every rail node, or the EN 15461 grid.' }
        positions_used: { type: integer, minimum: 2, description: 'Positions summed on each side of the excitation, its own included.' }
        band_centre_hz: { type: array, items: { type: number } }
        decay_rate_db_per_m: { type: array, items: { type: [number, 'null'] } }
        mean_500_2000_db_per_m: { type: number, description: 'Arithmetic mean of the 500–2000 Hz band decay rates, dB/m.' }
        harmonic_mean_500_2000_db_per_m: { type: [number, 'null'], description: 'Harmonic mean 1 / mean(1/DR) of the 500–2000 Hz bands, dB/m: the band-averaged radiating length were every band''s vibration power the same; reported, used for no decision (docs/decay.md). Null if a rate there is not positive.' }
        validity_limit_hz: { type: number, description: 'Upper limit of the beam model''s validity, Hz: the lower of the rail''s Timoshenko second-branch cut-on and the foot-flapping frequency (5000 Hz).' }
        beyond_validity: { type: array, items: { type: boolean }, description: 'Per band: its upper edge lies above validity_limit_hz (outside what the beam model describes).' }
    RoughnessFile:
      type: string
      description: |
        A record as text: optional `#` comment and blank lines, a header of two columns naming
        their units, then one `distance,displacement` sample per line with a constant step
        (0.01 to 5 mm, ±10 %), long enough for the processing asked for (16 wavelengths of
        `longest_band_m` plus 1.5 × `cutoff_m`: 5.5 m with the defaults); see the operation's
        description and docs/measured.md. The example is a synthetic 12 m record every 5 mm,
        long enough for every processing option.
      examples:
        - |
          # A synthetic record (not a measurement): 12 m every 5 mm, three sines.
          distance_mm,displacement_um
          0,7
          5,7
          10,6
          15,6
          20,6
          25,8
          30,10
          35,11
          40,11
          45,9
          50,6
          55,5
          60,6
          65,9
          70,13
          75,16
          80,18
          85,19
          90,19
          95,19
          100,21
          105,23
          110,26
          115,27
          120,27
          125,24
          130,20
          135,17
          140,15
          145,15
          150,16
          155,17
          160,16
          165,14
          170,12
          175,11
          180,11
          185,14
          190,17
          195,19
          200,19
          205,17
          210,13
          215,10
          220,9
          225,8
          230,7
          235,6
          240,3
          245,-1
          250,-5
          255,-9
          260,-10
          265,-9
          270,-8
          275,-6
          280,-6
          285,-7
          290,-9
          295,-10
          300,-10
          305,-9
          310,-7
          315,-7
          320,-9
          325,-12
          330,-17
          335,-21
          340,-23
          345,-23
          350,-22
          355,-21
          360,-22
          365,-23
          370,-25
          375,-26
          380,-24
          385,-21
          390,-17
          395,-13
          400,-12
          405,-13
          410,-14
          415,-16
          420,-16
          425,-15
          430,-13
          435,-12
          440,-13
          445,-15
          450,-17
          455,-18
          460,-17
          465,-14
          470,-10
          475,-6
          480,-4
          485,-2
          490,-2
          495,-1
          500,1
          505,5
          510,9
          515,11
          520,12
          525,10
          530,7
          535,5
          540,5
          545,7
          550,9
          555,11
          560,11
          565,11
          570,10
          575,11
          580,13
          585,17
          590,21
          595,25
          600,26
          605,25
          610,23
          615,22
          620,21
          625,22
          630,22
          635,22
          640,21
          645,17
          650,14
          655,11
          660,10
          665,12
          670,14
          675,16
          680,17
          685,16
          690,14
          695,13
          700,13
          705,15
          710,16
          715,16
          720,14
          725,10
          730,5
          735,1
          740,-2
          745,-3
          750,-3
          755,-3
          760,-5
          765,-7
          770,-10
          775,-12
          780,-11
          785,-9
          790,-7
          795,-5
          800,-5
          805,-7
          810,-10
          815,-13
          820,-14
          825,-15
          830,-14
          835,-15
          840,-17
          845,-21
          850,-24
          855,-27
          860,-27
          865,-26
          870,-23
          875,-20
          880,-19
          885,-19
          890,-19
          895,-19
          900,-18
          905,-15
          910,-12
          915,-10
          920,-10
          925,-12
          930,-15
          935,-18
          940,-18
          945,-17
          950,-15
          955,-13
          960,-12
          965,-12
          970,-12
          975,-12
          980,-9
          985,-5
          990,1
          995,5
          1000,7
          1005,7
          1010,6
          1015,6
          1020,6
          1025,8
          1030,10
          1035,11
          1040,11
          1045,9
          1050,6
          1055,5
          1060,6
          1065,9
          1070,13
          1075,16
          1080,18
          1085,19
          1090,19
          1095,19
          1100,21
          1105,23
          1110,26
          1115,27
          1120,27
          1125,24
          1130,20
          1135,17
          1140,15
          1145,15
          1150,16
          1155,17
          1160,16
          1165,14
          1170,12
          1175,11
          1180,11
          1185,14
          1190,17
          1195,19
          1200,19
          1205,17
          1210,13
          1215,10
          1220,9
          1225,8
          1230,7
          1235,6
          1240,3
          1245,-1
          1250,-5
          1255,-9
          1260,-10
          1265,-9
          1270,-8
          1275,-6
          1280,-6
          1285,-7
          1290,-9
          1295,-10
          1300,-10
          1305,-9
          1310,-7
          1315,-7
          1320,-9
          1325,-12
          1330,-17
          1335,-21
          1340,-23
          1345,-23
          1350,-22
          1355,-21
          1360,-22
          1365,-23
          1370,-25
          1375,-26
          1380,-24
          1385,-21
          1390,-17
          1395,-13
          1400,-12
          1405,-13
          1410,-14
          1415,-16
          1420,-16
          1425,-15
          1430,-13
          1435,-12
          1440,-13
          1445,-15
          1450,-17
          1455,-18
          1460,-17
          1465,-14
          1470,-10
          1475,-6
          1480,-4
          1485,-2
          1490,-2
          1495,-1
          1500,1
          1505,5
          1510,9
          1515,11
          1520,12
          1525,10
          1530,7
          1535,5
          1540,5
          1545,7
          1550,9
          1555,11
          1560,11
          1565,11
          1570,10
          1575,11
          1580,13
          1585,17
          1590,21
          1595,25
          1600,26
          1605,25
          1610,23
          1615,22
          1620,21
          1625,22
          1630,22
          1635,22
          1640,21
          1645,17
          1650,14
          1655,11
          1660,10
          1665,12
          1670,14
          1675,16
          1680,17
          1685,16
          1690,14
          1695,13
          1700,13
          1705,15
          1710,16
          1715,16
          1720,14
          1725,10
          1730,5
          1735,1
          1740,-2
          1745,-3
          1750,-3
          1755,-3
          1760,-5
          1765,-7
          1770,-10
          1775,-12
          1780,-11
          1785,-9
          1790,-7
          1795,-5
          1800,-5
          1805,-7
          1810,-10
          1815,-13
          1820,-14
          1825,-15
          1830,-14
          1835,-15
          1840,-17
          1845,-21
          1850,-24
          1855,-27
          1860,-27
          1865,-26
          1870,-23
          1875,-20
          1880,-19
          1885,-19
          1890,-19
          1895,-19
          1900,-18
          1905,-15
          1910,-12
          1915,-10
          1920,-10
          1925,-12
          1930,-15
          1935,-18
          1940,-18
          1945,-17
          1950,-15
          1955,-13
          1960,-12
          1965,-12
          1970,-12
          1975,-12
          1980,-9
          1985,-5
          1990,1
          1995,5
          2000,7
          2005,7
          2010,6
          2015,6
          2020,6
          2025,8
          2030,10
          2035,11
          2040,11
          2045,9
          2050,6
          2055,5
          2060,6
          2065,9
          2070,13
          2075,16
          2080,18
          2085,19
          2090,19
          2095,19
          2100,21
          2105,23
          2110,26
          2115,27
          2120,27
          2125,24
          2130,20
          2135,17
          2140,15
          2145,15
          2150,16
          2155,17
          2160,16
          2165,14
          2170,12
          2175,11
          2180,11
          2185,14
          2190,17
          2195,19
          2200,19
          2205,17
          2210,13
          2215,10
          2220,9
          2225,8
          2230,7
          2235,6
          2240,3
          2245,-1
          2250,-5
          2255,-9
          2260,-10
          2265,-9
          2270,-8
          2275,-6
          2280,-6
          2285,-7
          2290,-9
          2295,-10
          2300,-10
          2305,-9
          2310,-7
          2315,-7
          2320,-9
          2325,-12
          2330,-17
          2335,-21
          2340,-23
          2345,-23
          2350,-22
          2355,-21
          2360,-22
          2365,-23
          2370,-25
          2375,-26
          2380,-24
          2385,-21
          2390,-17
          2395,-13
          2400,-12
          2405,-13
          2410,-14
          2415,-16
          2420,-16
          2425,-15
          2430,-13
          2435,-12
          2440,-13
          2445,-15
          2450,-17
          2455,-18
          2460,-17
          2465,-14
          2470,-10
          2475,-6
          2480,-4
          2485,-2
          2490,-2
          2495,-1
          2500,1
          2505,5
          2510,9
          2515,11
          2520,12
          2525,10
          2530,7
          2535,5
          2540,5
          2545,7
          2550,9
          2555,11
          2560,11
          2565,11
          2570,10
          2575,11
          2580,13
          2585,17
          2590,21
          2595,25
          2600,26
          2605,25
          2610,23
          2615,22
          2620,21
          2625,22
          2630,22
          2635,22
          2640,21
          2645,17
          2650,14
          2655,11
          2660,10
          2665,12
          2670,14
          2675,16
          2680,17
          2685,16
          2690,14
          2695,13
          2700,13
          2705,15
          2710,16
          2715,16
          2720,14
          2725,10
          2730,5
          2735,1
          2740,-2
          2745,-3
          2750,-3
          2755,-3
          2760,-5
          2765,-7
          2770,-10
          2775,-12
          2780,-11
          2785,-9
          2790,-7
          2795,-5
          2800,-5
          2805,-7
          2810,-10
          2815,-13
          2820,-14
          2825,-15
          2830,-14
          2835,-15
          2840,-17
          2845,-21
          2850,-24
          2855,-27
          2860,-27
          2865,-26
          2870,-23
          2875,-20
          2880,-19
          2885,-19
          2890,-19
          2895,-19
          2900,-18
          2905,-15
          2910,-12
          2915,-10
          2920,-10
          2925,-12
          2930,-15
          2935,-18
          2940,-18
          2945,-17
          2950,-15
          2955,-13
          2960,-12
          2965,-12
          2970,-12
          2975,-12
          2980,-9
          2985,-5
          2990,1
          2995,5
          3000,7
          3005,7
          3010,6
          3015,6
          3020,6
          3025,8
          3030,10
          3035,11
          3040,11
          3045,9
          3050,6
          3055,5
          3060,6
          3065,9
          3070,13
          3075,16
          3080,18
          3085,19
          3090,19
          3095,19
          3100,21
          3105,23
          3110,26
          3115,27
          3120,27
          3125,24
          3130,20
          3135,17
          3140,15
          3145,15
          3150,16
          3155,17
          3160,16
          3165,14
          3170,12
          3175,11
          3180,11
          3185,14
          3190,17
          3195,19
          3200,19
          3205,17
          3210,13
          3215,10
          3220,9
          3225,8
          3230,7
          3235,6
          3240,3
          3245,-1
          3250,-5
          3255,-9
          3260,-10
          3265,-9
          3270,-8
          3275,-6
          3280,-6
          3285,-7
          3290,-9
          3295,-10
          3300,-10
          3305,-9
          3310,-7
          3315,-7
          3320,-9
          3325,-12
          3330,-17
          3335,-21
          3340,-23
          3345,-23
          3350,-22
          3355,-21
          3360,-22
          3365,-23
          3370,-25
          3375,-26
          3380,-24
          3385,-21
          3390,-17
          3395,-13
          3400,-12
          3405,-13
          3410,-14
          3415,-16
          3420,-16
          3425,-15
          3430,-13
          3435,-12
          3440,-13
          3445,-15
          3450,-17
          3455,-18
          3460,-17
          3465,-14
          3470,-10
          3475,-6
          3480,-4
          3485,-2
          3490,-2
          3495,-1
          3500,1
          3505,5
          3510,9
          3515,11
          3520,12
          3525,10
          3530,7
          3535,5
          3540,5
          3545,7
          3550,9
          3555,11
          3560,11
          3565,11
          3570,10
          3575,11
          3580,13
          3585,17
          3590,21
          3595,25
          3600,26
          3605,25
          3610,23
          3615,22
          3620,21
          3625,22
          3630,22
          3635,22
          3640,21
          3645,17
          3650,14
          3655,11
          3660,10
          3665,12
          3670,14
          3675,16
          3680,17
          3685,16
          3690,14
          3695,13
          3700,13
          3705,15
          3710,16
          3715,16
          3720,14
          3725,10
          3730,5
          3735,1
          3740,-2
          3745,-3
          3750,-3
          3755,-3
          3760,-5
          3765,-7
          3770,-10
          3775,-12
          3780,-11
          3785,-9
          3790,-7
          3795,-5
          3800,-5
          3805,-7
          3810,-10
          3815,-13
          3820,-14
          3825,-15
          3830,-14
          3835,-15
          3840,-17
          3845,-21
          3850,-24
          3855,-27
          3860,-27
          3865,-26
          3870,-23
          3875,-20
          3880,-19
          3885,-19
          3890,-19
          3895,-19
          3900,-18
          3905,-15
          3910,-12
          3915,-10
          3920,-10
          3925,-12
          3930,-15
          3935,-18
          3940,-18
          3945,-17
          3950,-15
          3955,-13
          3960,-12
          3965,-12
          3970,-12
          3975,-12
          3980,-9
          3985,-5
          3990,1
          3995,5
          4000,7
          4005,7
          4010,6
          4015,6
          4020,6
          4025,8
          4030,10
          4035,11
          4040,11
          4045,9
          4050,6
          4055,5
          4060,6
          4065,9
          4070,13
          4075,16
          4080,18
          4085,19
          4090,19
          4095,19
          4100,21
          4105,23
          4110,26
          4115,27
          4120,27
          4125,24
          4130,20
          4135,17
          4140,15
          4145,15
          4150,16
          4155,17
          4160,16
          4165,14
          4170,12
          4175,11
          4180,11
          4185,14
          4190,17
          4195,19
          4200,19
          4205,17
          4210,13
          4215,10
          4220,9
          4225,8
          4230,7
          4235,6
          4240,3
          4245,-1
          4250,-5
          4255,-9
          4260,-10
          4265,-9
          4270,-8
          4275,-6
          4280,-6
          4285,-7
          4290,-9
          4295,-10
          4300,-10
          4305,-9
          4310,-7
          4315,-7
          4320,-9
          4325,-12
          4330,-17
          4335,-21
          4340,-23
          4345,-23
          4350,-22
          4355,-21
          4360,-22
          4365,-23
          4370,-25
          4375,-26
          4380,-24
          4385,-21
          4390,-17
          4395,-13
          4400,-12
          4405,-13
          4410,-14
          4415,-16
          4420,-16
          4425,-15
          4430,-13
          4435,-12
          4440,-13
          4445,-15
          4450,-17
          4455,-18
          4460,-17
          4465,-14
          4470,-10
          4475,-6
          4480,-4
          4485,-2
          4490,-2
          4495,-1
          4500,1
          4505,5
          4510,9
          4515,11
          4520,12
          4525,10
          4530,7
          4535,5
          4540,5
          4545,7
          4550,9
          4555,11
          4560,11
          4565,11
          4570,10
          4575,11
          4580,13
          4585,17
          4590,21
          4595,25
          4600,26
          4605,25
          4610,23
          4615,22
          4620,21
          4625,22
          4630,22
          4635,22
          4640,21
          4645,17
          4650,14
          4655,11
          4660,10
          4665,12
          4670,14
          4675,16
          4680,17
          4685,16
          4690,14
          4695,13
          4700,13
          4705,15
          4710,16
          4715,16
          4720,14
          4725,10
          4730,5
          4735,1
          4740,-2
          4745,-3
          4750,-3
          4755,-3
          4760,-5
          4765,-7
          4770,-10
          4775,-12
          4780,-11
          4785,-9
          4790,-7
          4795,-5
          4800,-5
          4805,-7
          4810,-10
          4815,-13
          4820,-14
          4825,-15
          4830,-14
          4835,-15
          4840,-17
          4845,-21
          4850,-24
          4855,-27
          4860,-27
          4865,-26
          4870,-23
          4875,-20
          4880,-19
          4885,-19
          4890,-19
          4895,-19
          4900,-18
          4905,-15
          4910,-12
          4915,-10
          4920,-10
          4925,-12
          4930,-15
          4935,-18
          4940,-18
          4945,-17
          4950,-15
          4955,-13
          4960,-12
          4965,-12
          4970,-12
          4975,-12
          4980,-9
          4985,-5
          4990,1
          4995,5
          5000,7
          5005,7
          5010,6
          5015,6
          5020,6
          5025,8
          5030,10
          5035,11
          5040,11
          5045,9
          5050,6
          5055,5
          5060,6
          5065,9
          5070,13
          5075,16
          5080,18
          5085,19
          5090,19
          5095,19
          5100,21
          5105,23
          5110,26
          5115,27
          5120,27
          5125,24
          5130,20
          5135,17
          5140,15
          5145,15
          5150,16
          5155,17
          5160,16
          5165,14
          5170,12
          5175,11
          5180,11
          5185,14
          5190,17
          5195,19
          5200,19
          5205,17
          5210,13
          5215,10
          5220,9
          5225,8
          5230,7
          5235,6
          5240,3
          5245,-1
          5250,-5
          5255,-9
          5260,-10
          5265,-9
          5270,-8
          5275,-6
          5280,-6
          5285,-7
          5290,-9
          5295,-10
          5300,-10
          5305,-9
          5310,-7
          5315,-7
          5320,-9
          5325,-12
          5330,-17
          5335,-21
          5340,-23
          5345,-23
          5350,-22
          5355,-21
          5360,-22
          5365,-23
          5370,-25
          5375,-26
          5380,-24
          5385,-21
          5390,-17
          5395,-13
          5400,-12
          5405,-13
          5410,-14
          5415,-16
          5420,-16
          5425,-15
          5430,-13
          5435,-12
          5440,-13
          5445,-15
          5450,-17
          5455,-18
          5460,-17
          5465,-14
          5470,-10
          5475,-6
          5480,-4
          5485,-2
          5490,-2
          5495,-1
          5500,1
          5505,5
          5510,9
          5515,11
          5520,12
          5525,10
          5530,7
          5535,5
          5540,5
          5545,7
          5550,9
          5555,11
          5560,11
          5565,11
          5570,10
          5575,11
          5580,13
          5585,17
          5590,21
          5595,25
          5600,26
          5605,25
          5610,23
          5615,22
          5620,21
          5625,22
          5630,22
          5635,22
          5640,21
          5645,17
          5650,14
          5655,11
          5660,10
          5665,12
          5670,14
          5675,16
          5680,17
          5685,16
          5690,14
          5695,13
          5700,13
          5705,15
          5710,16
          5715,16
          5720,14
          5725,10
          5730,5
          5735,1
          5740,-2
          5745,-3
          5750,-3
          5755,-3
          5760,-5
          5765,-7
          5770,-10
          5775,-12
          5780,-11
          5785,-9
          5790,-7
          5795,-5
          5800,-5
          5805,-7
          5810,-10
          5815,-13
          5820,-14
          5825,-15
          5830,-14
          5835,-15
          5840,-17
          5845,-21
          5850,-24
          5855,-27
          5860,-27
          5865,-26
          5870,-23
          5875,-20
          5880,-19
          5885,-19
          5890,-19
          5895,-19
          5900,-18
          5905,-15
          5910,-12
          5915,-10
          5920,-10
          5925,-12
          5930,-15
          5935,-18
          5940,-18
          5945,-17
          5950,-15
          5955,-13
          5960,-12
          5965,-12
          5970,-12
          5975,-12
          5980,-9
          5985,-5
          5990,1
          5995,5
          6000,7
          6005,7
          6010,6
          6015,6
          6020,6
          6025,8
          6030,10
          6035,11
          6040,11
          6045,9
          6050,6
          6055,5
          6060,6
          6065,9
          6070,13
          6075,16
          6080,18
          6085,19
          6090,19
          6095,19
          6100,21
          6105,23
          6110,26
          6115,27
          6120,27
          6125,24
          6130,20
          6135,17
          6140,15
          6145,15
          6150,16
          6155,17
          6160,16
          6165,14
          6170,12
          6175,11
          6180,11
          6185,14
          6190,17
          6195,19
          6200,19
          6205,17
          6210,13
          6215,10
          6220,9
          6225,8
          6230,7
          6235,6
          6240,3
          6245,-1
          6250,-5
          6255,-9
          6260,-10
          6265,-9
          6270,-8
          6275,-6
          6280,-6
          6285,-7
          6290,-9
          6295,-10
          6300,-10
          6305,-9
          6310,-7
          6315,-7
          6320,-9
          6325,-12
          6330,-17
          6335,-21
          6340,-23
          6345,-23
          6350,-22
          6355,-21
          6360,-22
          6365,-23
          6370,-25
          6375,-26
          6380,-24
          6385,-21
          6390,-17
          6395,-13
          6400,-12
          6405,-13
          6410,-14
          6415,-16
          6420,-16
          6425,-15
          6430,-13
          6435,-12
          6440,-13
          6445,-15
          6450,-17
          6455,-18
          6460,-17
          6465,-14
          6470,-10
          6475,-6
          6480,-4
          6485,-2
          6490,-2
          6495,-1
          6500,1
          6505,5
          6510,9
          6515,11
          6520,12
          6525,10
          6530,7
          6535,5
          6540,5
          6545,7
          6550,9
          6555,11
          6560,11
          6565,11
          6570,10
          6575,11
          6580,13
          6585,17
          6590,21
          6595,25
          6600,26
          6605,25
          6610,23
          6615,22
          6620,21
          6625,22
          6630,22
          6635,22
          6640,21
          6645,17
          6650,14
          6655,11
          6660,10
          6665,12
          6670,14
          6675,16
          6680,17
          6685,16
          6690,14
          6695,13
          6700,13
          6705,15
          6710,16
          6715,16
          6720,14
          6725,10
          6730,5
          6735,1
          6740,-2
          6745,-3
          6750,-3
          6755,-3
          6760,-5
          6765,-7
          6770,-10
          6775,-12
          6780,-11
          6785,-9
          6790,-7
          6795,-5
          6800,-5
          6805,-7
          6810,-10
          6815,-13
          6820,-14
          6825,-15
          6830,-14
          6835,-15
          6840,-17
          6845,-21
          6850,-24
          6855,-27
          6860,-27
          6865,-26
          6870,-23
          6875,-20
          6880,-19
          6885,-19
          6890,-19
          6895,-19
          6900,-18
          6905,-15
          6910,-12
          6915,-10
          6920,-10
          6925,-12
          6930,-15
          6935,-18
          6940,-18
          6945,-17
          6950,-15
          6955,-13
          6960,-12
          6965,-12
          6970,-12
          6975,-12
          6980,-9
          6985,-5
          6990,1
          6995,5
          7000,7
          7005,7
          7010,6
          7015,6
          7020,6
          7025,8
          7030,10
          7035,11
          7040,11
          7045,9
          7050,6
          7055,5
          7060,6
          7065,9
          7070,13
          7075,16
          7080,18
          7085,19
          7090,19
          7095,19
          7100,21
          7105,23
          7110,26
          7115,27
          7120,27
          7125,24
          7130,20
          7135,17
          7140,15
          7145,15
          7150,16
          7155,17
          7160,16
          7165,14
          7170,12
          7175,11
          7180,11
          7185,14
          7190,17
          7195,19
          7200,19
          7205,17
          7210,13
          7215,10
          7220,9
          7225,8
          7230,7
          7235,6
          7240,3
          7245,-1
          7250,-5
          7255,-9
          7260,-10
          7265,-9
          7270,-8
          7275,-6
          7280,-6
          7285,-7
          7290,-9
          7295,-10
          7300,-10
          7305,-9
          7310,-7
          7315,-7
          7320,-9
          7325,-12
          7330,-17
          7335,-21
          7340,-23
          7345,-23
          7350,-22
          7355,-21
          7360,-22
          7365,-23
          7370,-25
          7375,-26
          7380,-24
          7385,-21
          7390,-17
          7395,-13
          7400,-12
          7405,-13
          7410,-14
          7415,-16
          7420,-16
          7425,-15
          7430,-13
          7435,-12
          7440,-13
          7445,-15
          7450,-17
          7455,-18
          7460,-17
          7465,-14
          7470,-10
          7475,-6
          7480,-4
          7485,-2
          7490,-2
          7495,-1
          7500,1
          7505,5
          7510,9
          7515,11
          7520,12
          7525,10
          7530,7
          7535,5
          7540,5
          7545,7
          7550,9
          7555,11
          7560,11
          7565,11
          7570,10
          7575,11
          7580,13
          7585,17
          7590,21
          7595,25
          7600,26
          7605,25
          7610,23
          7615,22
          7620,21
          7625,22
          7630,22
          7635,22
          7640,21
          7645,17
          7650,14
          7655,11
          7660,10
          7665,12
          7670,14
          7675,16
          7680,17
          7685,16
          7690,14
          7695,13
          7700,13
          7705,15
          7710,16
          7715,16
          7720,14
          7725,10
          7730,5
          7735,1
          7740,-2
          7745,-3
          7750,-3
          7755,-3
          7760,-5
          7765,-7
          7770,-10
          7775,-12
          7780,-11
          7785,-9
          7790,-7
          7795,-5
          7800,-5
          7805,-7
          7810,-10
          7815,-13
          7820,-14
          7825,-15
          7830,-14
          7835,-15
          7840,-17
          7845,-21
          7850,-24
          7855,-27
          7860,-27
          7865,-26
          7870,-23
          7875,-20
          7880,-19
          7885,-19
          7890,-19
          7895,-19
          7900,-18
          7905,-15
          7910,-12
          7915,-10
          7920,-10
          7925,-12
          7930,-15
          7935,-18
          7940,-18
          7945,-17
          7950,-15
          7955,-13
          7960,-12
          7965,-12
          7970,-12
          7975,-12
          7980,-9
          7985,-5
          7990,1
          7995,5
          8000,7
          8005,7
          8010,6
          8015,6
          8020,6
          8025,8
          8030,10
          8035,11
          8040,11
          8045,9
          8050,6
          8055,5
          8060,6
          8065,9
          8070,13
          8075,16
          8080,18
          8085,19
          8090,19
          8095,19
          8100,21
          8105,23
          8110,26
          8115,27
          8120,27
          8125,24
          8130,20
          8135,17
          8140,15
          8145,15
          8150,16
          8155,17
          8160,16
          8165,14
          8170,12
          8175,11
          8180,11
          8185,14
          8190,17
          8195,19
          8200,19
          8205,17
          8210,13
          8215,10
          8220,9
          8225,8
          8230,7
          8235,6
          8240,3
          8245,-1
          8250,-5
          8255,-9
          8260,-10
          8265,-9
          8270,-8
          8275,-6
          8280,-6
          8285,-7
          8290,-9
          8295,-10
          8300,-10
          8305,-9
          8310,-7
          8315,-7
          8320,-9
          8325,-12
          8330,-17
          8335,-21
          8340,-23
          8345,-23
          8350,-22
          8355,-21
          8360,-22
          8365,-23
          8370,-25
          8375,-26
          8380,-24
          8385,-21
          8390,-17
          8395,-13
          8400,-12
          8405,-13
          8410,-14
          8415,-16
          8420,-16
          8425,-15
          8430,-13
          8435,-12
          8440,-13
          8445,-15
          8450,-17
          8455,-18
          8460,-17
          8465,-14
          8470,-10
          8475,-6
          8480,-4
          8485,-2
          8490,-2
          8495,-1
          8500,1
          8505,5
          8510,9
          8515,11
          8520,12
          8525,10
          8530,7
          8535,5
          8540,5
          8545,7
          8550,9
          8555,11
          8560,11
          8565,11
          8570,10
          8575,11
          8580,13
          8585,17
          8590,21
          8595,25
          8600,26
          8605,25
          8610,23
          8615,22
          8620,21
          8625,22
          8630,22
          8635,22
          8640,21
          8645,17
          8650,14
          8655,11
          8660,10
          8665,12
          8670,14
          8675,16
          8680,17
          8685,16
          8690,14
          8695,13
          8700,13
          8705,15
          8710,16
          8715,16
          8720,14
          8725,10
          8730,5
          8735,1
          8740,-2
          8745,-3
          8750,-3
          8755,-3
          8760,-5
          8765,-7
          8770,-10
          8775,-12
          8780,-11
          8785,-9
          8790,-7
          8795,-5
          8800,-5
          8805,-7
          8810,-10
          8815,-13
          8820,-14
          8825,-15
          8830,-14
          8835,-15
          8840,-17
          8845,-21
          8850,-24
          8855,-27
          8860,-27
          8865,-26
          8870,-23
          8875,-20
          8880,-19
          8885,-19
          8890,-19
          8895,-19
          8900,-18
          8905,-15
          8910,-12
          8915,-10
          8920,-10
          8925,-12
          8930,-15
          8935,-18
          8940,-18
          8945,-17
          8950,-15
          8955,-13
          8960,-12
          8965,-12
          8970,-12
          8975,-12
          8980,-9
          8985,-5
          8990,1
          8995,5
          9000,7
          9005,7
          9010,6
          9015,6
          9020,6
          9025,8
          9030,10
          9035,11
          9040,11
          9045,9
          9050,6
          9055,5
          9060,6
          9065,9
          9070,13
          9075,16
          9080,18
          9085,19
          9090,19
          9095,19
          9100,21
          9105,23
          9110,26
          9115,27
          9120,27
          9125,24
          9130,20
          9135,17
          9140,15
          9145,15
          9150,16
          9155,17
          9160,16
          9165,14
          9170,12
          9175,11
          9180,11
          9185,14
          9190,17
          9195,19
          9200,19
          9205,17
          9210,13
          9215,10
          9220,9
          9225,8
          9230,7
          9235,6
          9240,3
          9245,-1
          9250,-5
          9255,-9
          9260,-10
          9265,-9
          9270,-8
          9275,-6
          9280,-6
          9285,-7
          9290,-9
          9295,-10
          9300,-10
          9305,-9
          9310,-7
          9315,-7
          9320,-9
          9325,-12
          9330,-17
          9335,-21
          9340,-23
          9345,-23
          9350,-22
          9355,-21
          9360,-22
          9365,-23
          9370,-25
          9375,-26
          9380,-24
          9385,-21
          9390,-17
          9395,-13
          9400,-12
          9405,-13
          9410,-14
          9415,-16
          9420,-16
          9425,-15
          9430,-13
          9435,-12
          9440,-13
          9445,-15
          9450,-17
          9455,-18
          9460,-17
          9465,-14
          9470,-10
          9475,-6
          9480,-4
          9485,-2
          9490,-2
          9495,-1
          9500,1
          9505,5
          9510,9
          9515,11
          9520,12
          9525,10
          9530,7
          9535,5
          9540,5
          9545,7
          9550,9
          9555,11
          9560,11
          9565,11
          9570,10
          9575,11
          9580,13
          9585,17
          9590,21
          9595,25
          9600,26
          9605,25
          9610,23
          9615,22
          9620,21
          9625,22
          9630,22
          9635,22
          9640,21
          9645,17
          9650,14
          9655,11
          9660,10
          9665,12
          9670,14
          9675,16
          9680,17
          9685,16
          9690,14
          9695,13
          9700,13
          9705,15
          9710,16
          9715,16
          9720,14
          9725,10
          9730,5
          9735,1
          9740,-2
          9745,-3
          9750,-3
          9755,-3
          9760,-5
          9765,-7
          9770,-10
          9775,-12
          9780,-11
          9785,-9
          9790,-7
          9795,-5
          9800,-5
          9805,-7
          9810,-10
          9815,-13
          9820,-14
          9825,-15
          9830,-14
          9835,-15
          9840,-17
          9845,-21
          9850,-24
          9855,-27
          9860,-27
          9865,-26
          9870,-23
          9875,-20
          9880,-19
          9885,-19
          9890,-19
          9895,-19
          9900,-18
          9905,-15
          9910,-12
          9915,-10
          9920,-10
          9925,-12
          9930,-15
          9935,-18
          9940,-18
          9945,-17
          9950,-15
          9955,-13
          9960,-12
          9965,-12
          9970,-12
          9975,-12
          9980,-9
          9985,-5
          9990,1
          9995,5
          10000,7
          10005,7
          10010,6
          10015,6
          10020,6
          10025,8
          10030,10
          10035,11
          10040,11
          10045,9
          10050,6
          10055,5
          10060,6
          10065,9
          10070,13
          10075,16
          10080,18
          10085,19
          10090,19
          10095,19
          10100,21
          10105,23
          10110,26
          10115,27
          10120,27
          10125,24
          10130,20
          10135,17
          10140,15
          10145,15
          10150,16
          10155,17
          10160,16
          10165,14
          10170,12
          10175,11
          10180,11
          10185,14
          10190,17
          10195,19
          10200,19
          10205,17
          10210,13
          10215,10
          10220,9
          10225,8
          10230,7
          10235,6
          10240,3
          10245,-1
          10250,-5
          10255,-9
          10260,-10
          10265,-9
          10270,-8
          10275,-6
          10280,-6
          10285,-7
          10290,-9
          10295,-10
          10300,-10
          10305,-9
          10310,-7
          10315,-7
          10320,-9
          10325,-12
          10330,-17
          10335,-21
          10340,-23
          10345,-23
          10350,-22
          10355,-21
          10360,-22
          10365,-23
          10370,-25
          10375,-26
          10380,-24
          10385,-21
          10390,-17
          10395,-13
          10400,-12
          10405,-13
          10410,-14
          10415,-16
          10420,-16
          10425,-15
          10430,-13
          10435,-12
          10440,-13
          10445,-15
          10450,-17
          10455,-18
          10460,-17
          10465,-14
          10470,-10
          10475,-6
          10480,-4
          10485,-2
          10490,-2
          10495,-1
          10500,1
          10505,5
          10510,9
          10515,11
          10520,12
          10525,10
          10530,7
          10535,5
          10540,5
          10545,7
          10550,9
          10555,11
          10560,11
          10565,11
          10570,10
          10575,11
          10580,13
          10585,17
          10590,21
          10595,25
          10600,26
          10605,25
          10610,23
          10615,22
          10620,21
          10625,22
          10630,22
          10635,22
          10640,21
          10645,17
          10650,14
          10655,11
          10660,10
          10665,12
          10670,14
          10675,16
          10680,17
          10685,16
          10690,14
          10695,13
          10700,13
          10705,15
          10710,16
          10715,16
          10720,14
          10725,10
          10730,5
          10735,1
          10740,-2
          10745,-3
          10750,-3
          10755,-3
          10760,-5
          10765,-7
          10770,-10
          10775,-12
          10780,-11
          10785,-9
          10790,-7
          10795,-5
          10800,-5
          10805,-7
          10810,-10
          10815,-13
          10820,-14
          10825,-15
          10830,-14
          10835,-15
          10840,-17
          10845,-21
          10850,-24
          10855,-27
          10860,-27
          10865,-26
          10870,-23
          10875,-20
          10880,-19
          10885,-19
          10890,-19
          10895,-19
          10900,-18
          10905,-15
          10910,-12
          10915,-10
          10920,-10
          10925,-12
          10930,-15
          10935,-18
          10940,-18
          10945,-17
          10950,-15
          10955,-13
          10960,-12
          10965,-12
          10970,-12
          10975,-12
          10980,-9
          10985,-5
          10990,1
          10995,5
          11000,7
          11005,7
          11010,6
          11015,6
          11020,6
          11025,8
          11030,10
          11035,11
          11040,11
          11045,9
          11050,6
          11055,5
          11060,6
          11065,9
          11070,13
          11075,16
          11080,18
          11085,19
          11090,19
          11095,19
          11100,21
          11105,23
          11110,26
          11115,27
          11120,27
          11125,24
          11130,20
          11135,17
          11140,15
          11145,15
          11150,16
          11155,17
          11160,16
          11165,14
          11170,12
          11175,11
          11180,11
          11185,14
          11190,17
          11195,19
          11200,19
          11205,17
          11210,13
          11215,10
          11220,9
          11225,8
          11230,7
          11235,6
          11240,3
          11245,-1
          11250,-5
          11255,-9
          11260,-10
          11265,-9
          11270,-8
          11275,-6
          11280,-6
          11285,-7
          11290,-9
          11295,-10
          11300,-10
          11305,-9
          11310,-7
          11315,-7
          11320,-9
          11325,-12
          11330,-17
          11335,-21
          11340,-23
          11345,-23
          11350,-22
          11355,-21
          11360,-22
          11365,-23
          11370,-25
          11375,-26
          11380,-24
          11385,-21
          11390,-17
          11395,-13
          11400,-12
          11405,-13
          11410,-14
          11415,-16
          11420,-16
          11425,-15
          11430,-13
          11435,-12
          11440,-13
          11445,-15
          11450,-17
          11455,-18
          11460,-17
          11465,-14
          11470,-10
          11475,-6
          11480,-4
          11485,-2
          11490,-2
          11495,-1
          11500,1
          11505,5
          11510,9
          11515,11
          11520,12
          11525,10
          11530,7
          11535,5
          11540,5
          11545,7
          11550,9
          11555,11
          11560,11
          11565,11
          11570,10
          11575,11
          11580,13
          11585,17
          11590,21
          11595,25
          11600,26
          11605,25
          11610,23
          11615,22
          11620,21
          11625,22
          11630,22
          11635,22
          11640,21
          11645,17
          11650,14
          11655,11
          11660,10
          11665,12
          11670,14
          11675,16
          11680,17
          11685,16
          11690,14
          11695,13
          11700,13
          11705,15
          11710,16
          11715,16
          11720,14
          11725,10
          11730,5
          11735,1
          11740,-2
          11745,-3
          11750,-3
          11755,-3
          11760,-5
          11765,-7
          11770,-10
          11775,-12
          11780,-11
          11785,-9
          11790,-7
          11795,-5
          11800,-5
          11805,-7
          11810,-10
          11815,-13
          11820,-14
          11825,-15
          11830,-14
          11835,-15
          11840,-17
          11845,-21
          11850,-24
          11855,-27
          11860,-27
          11865,-26
          11870,-23
          11875,-20
          11880,-19
          11885,-19
          11890,-19
          11895,-19
          11900,-18
          11905,-15
          11910,-12
          11915,-10
          11920,-10
          11925,-12
          11930,-15
          11935,-18
          11940,-18
          11945,-17
          11950,-15
          11955,-13
          11960,-12
          11965,-12
          11970,-12
          11975,-12
          11980,-9
          11985,-5
          11990,1
          11995,5
          12000,7
    StudySpec:
      type: object
      additionalProperties: false
      required: [axes]
      properties:
        name: { type: string, maxLength: 200 }
        base:
          description: The base job spec (every field optional).
          allOf: [ { $ref: '#/components/schemas/JobSpec' } ]
        axes:
          type: array
          minItems: 1
          maxItems: 4
          items: { $ref: '#/components/schemas/StudyAxis' }
        combine: { type: string, enum: [grid, zip] }
        seeds:
          oneOf:
            - { type: 'null' }
            - { type: integer, minimum: 1, maximum: 100 }
            - { type: array, minItems: 1, maxItems: 100, items: { type: integer, minimum: 0, maximum: 18446744073709551615 } }
        baseline:
          oneOf:
            - { type: 'null' }
            - type: object
              additionalProperties: false
              required: [point]
              properties: { point: { type: integer, minimum: 0 } }
            - type: object
              additionalProperties: false
              required: [set]
              properties:
                set:
                  type: object
                  description: Fields of the base spec to override for the baseline, by path.
                  propertyNames: { $ref: '#/components/schemas/StudyPath' }
        robust: { $ref: '#/components/schemas/RobustSpec' }
    RobustSpec:
      type: [object, 'null']
      additionalProperties: false
      description: |
        Judge every design over the conditions of its site (docs/studies.md, "Robust
        designs"): each site temperature × each tolerance sample is one condition, and every
        design runs every condition on every seed (the same conditions and seeds for every
        design, so comparisons stay paired). A row's `metrics` are then the nominal design's
        (20 °C, the nominal part) and its `robust` cells the statistic over the conditions.
        Every bad value is a 422 naming its field (`robust.temperatures[1].weight`, …).
      properties:
        temperatures:
          type: [array, 'null']
          minItems: 1
          maxItems: 24
          description: 'The site''s elastomer temperatures with their weights (default: the reference 20 °C alone), e.g. the monthly means of a year weighted by their days. Each condition sets `track.elastomer_temperature_c`, which an axis, the base or a baseline''s `set` may then not set (a 422). Weights ≥ 0, normalised to sum to 1 (their sum must be > 0).'
          items:
            type: object
            additionalProperties: false
            required: [temperature_c, weight]
            properties:
              temperature_c: { type: number, minimum: -40, maximum: 60, description: 'Elastomer temperature, °C.' }
              weight: { type: number, minimum: 0, description: 'Relative weight (e.g. days, or share of the traffic).' }
        tolerances:
          type: object
          additionalProperties: false
          description: 'Relative manufacturing tolerances of the absorber (each optional). With any, every condition freezes the absorber at its nominal 20 °C tuning (the tuned elastomer, `tuning_hz` cleared) and then multiplies the elastomer''s constants by the stiffness factor and the absorber mass (lumped mass or beam mass per length) by the mass factor, so that the absorber detunes. Not for the `two_frequency` damper (a 422). A track without a damper is the same at every condition.'
          properties:
            elastomer_stiffness: { $ref: '#/components/schemas/ToleranceDistribution' }
            absorber_mass: { $ref: '#/components/schemas/ToleranceDistribution' }
        samples:
          type: [integer, 'null']
          minimum: 1
          maximum: 64
          description: 'Tolerance samples N (default 8 with tolerances; without them it must be 1 or absent). Sample j''s factors are drawn from `seed` and j alone (ChaCha20), the same for every design. Temperatures × samples at most 256.'
        seed: { type: integer, minimum: 0, maximum: 18446744073709551615, description: 'Seed of the tolerance draws (default 1).' }
        statistic:
          description: 'The statistic over the conditions of each seed''s values (default `expected`): `expected` the weighted mean; `worst` the largest value of a lower-is-better metric, the smallest of a higher-is-better one; `{"quantile": p}` the weighted p-quantile (0 ≤ p ≤ 1) of the values as they are (0.9 of a growth rate is its bad tail), the smallest value whose cumulative weight reaches p.'
          oneOf:
            - { type: string, enum: [expected, worst] }
            - type: object
              additionalProperties: false
              required: [quantile]
              properties: { quantile: { type: number, minimum: 0, maximum: 1 } }
        spread:
          type: array
          minItems: 2
          maxItems: 2
          items: { type: number, minimum: 0, maximum: 1 }
          description: 'The lower and upper weighted quantiles of the spread of the conditions'' means (default [0.05, 0.95]; lower ≤ upper).'
    ToleranceDistribution:
      description: 'A relative tolerance (a factor of mean 1 on the parameter): `{"uniform": {"plus_minus": a}}` uniform on [1 − a, 1 + a] (0 ≤ a ≤ 0.9), or `{"normal": {"sd": s}}` 1 + s·z with z standard normal truncated at ±3 (0 ≤ s ≤ 0.25).'
      oneOf:
        - { type: 'null' }
        - type: object
          additionalProperties: false
          required: [uniform]
          properties:
            uniform:
              type: object
              additionalProperties: false
              required: [plus_minus]
              properties: { plus_minus: { type: number, minimum: 0, maximum: 0.9 } }
        - type: object
          additionalProperties: false
          required: [normal]
          properties:
            normal:
              type: object
              additionalProperties: false
              required: [sd]
              properties: { sd: { type: number, minimum: 0, maximum: 0.25 } }
    RobustCell:
      type: [object, 'null']
      description: One metric's robust value at one design, every value in the column's unit; null for a band column.
      required: [by_seed, stat, by_condition, spread, difference, paired]
      properties:
        by_seed:
          type: array
          description: 'Each seed''s statistic over the conditions, in `seeds` order; null where some condition of that seed gave no value.'
          items: { type: [number, 'null'] }
        stat: { $ref: '#/components/schemas/Stat' }
        by_condition:
          type: array
          description: 'Each condition''s mean over the seeds, in `robust.conditions` order.'
          items: { type: [number, 'null'] }
        spread:
          type: [object, 'null']
          description: 'The spread of the conditions'' means: min, max and the weighted quantiles `spread` of the input (low, high); null if some condition has no value.'
          required: [min, max, low, high]
          properties:
            min: { type: number }
            max: { type: number }
            low: { type: number }
            high: { type: number }
        difference: { type: [number, 'null'], description: 'Robust mean minus the baseline''s robust mean; null for a baseline row.' }
        paired:
          description: 'The paired comparison of the robust values with the baseline''s, seed by seed (the conditions being the same); null for a baseline row or a deterministic metric.'
          $ref: '#/components/schemas/StudyResults/properties/rows/items/properties/metrics/items/properties/paired'
    RobustResults:
      type: object
      description: The conditions of a robust study, its statistic and the best design by the robust values.
      required: [conditions, statistic, spread, best]
      properties:
        conditions:
          type: array
          items:
            type: object
            required: [temperature, temperature_c, sample, factors, weight]
            properties:
              temperature: { type: integer, minimum: 0, description: Index into `robust.temperatures`. }
              temperature_c: { type: number, description: 'Elastomer temperature, °C.' }
              sample: { type: [integer, 'null'], minimum: 0, description: The tolerance sample (null without tolerances). }
              factors:
                type: object
                required: [elastomer_stiffness, absorber_mass]
                properties:
                  elastomer_stiffness: { type: number, exclusiveMinimum: 0 }
                  absorber_mass: { type: number, exclusiveMinimum: 0 }
              weight: { type: number, minimum: 0, description: The normalised weight (all conditions sum to 1). }
        statistic: { $ref: '#/components/schemas/RobustSpec/properties/statistic' }
        spread: { type: array, items: { type: number } }
        best: { $ref: '#/components/schemas/StudyResults/properties/best' }
    StudyAxis:
      description: |
        One axis of a study: a job-spec field by its path and either the values it takes
        (`values`) or, on a numeric field, a `range` that makes them. Every value (and every
        value a range makes) must be one the field takes: of its type and in its range, as a
        job spec would give it (`axes[0].values[3]` names the one that is not), so each path
        has its own variant whose values are that field's schema. A range makes
        floating-point values, so a field that takes whole numbers (`track.bays`,
        `iterations`, …) is varied by `values` only.
      oneOf:
        # BEGIN per-path variants (written by tools/study_axes.py; do not edit by hand)
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'contact' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/contact' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'contact_stiffness_n_per_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/contact_stiffness_n_per_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'initial_roughness' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/initial_roughness' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'initial_roughness.levels_db' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/initial_roughness/properties/levels_db' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'initial_roughness.measured' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/initial_roughness/properties/measured' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'initial_roughness.measured.mode' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/initial_roughness/properties/measured/properties/mode' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'initial_roughness.measured.record' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/initial_roughness/properties/measured/properties/record' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'initial_roughness.spectrum' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/initial_roughness/properties/spectrum' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'iterations' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/iterations' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'keep_profiles' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/keep_profiles' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'modal' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/modal' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'modal.cutoff_hz' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/modal/properties/cutoff_hz' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'modal.reduction_cutoff_hz' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/modal/properties/reduction_cutoff_hz' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'modal.residual_correction' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/modal/properties/residual_correction' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'name' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/name' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'passes_per_iteration' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/passes_per_iteration' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'step_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/step_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/track' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.ballast' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/ballast' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.ballast.damping_n_s_per_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/SpringDamper/properties/damping_n_s_per_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.ballast.stiffness_n_per_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/SpringDamper/properties/stiffness_n_per_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.bays' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/bays' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.clip_length_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/clip_length_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.clip_model' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/clip_model' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.continuous_beam' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/continuous_beam' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.continuous_beam.bending_stiffness_n_m2' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/DamperBeam/properties/bending_stiffness_n_m2' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.continuous_beam.mass_per_length_kg_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/DamperBeam/properties/mass_per_length_kg_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.continuous_beam.radius_of_gyration_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/DamperBeam/properties/radius_of_gyration_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.continuous_beam.shear_stiffness_n' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/DamperBeam/properties/shear_stiffness_n' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.damper' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/damper' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.discrete_beam' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/discrete_beam' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.discrete_beam.bending_stiffness_n_m2' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/DamperBeam/properties/bending_stiffness_n_m2' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.discrete_beam.mass_per_length_kg_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/DamperBeam/properties/mass_per_length_kg_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.discrete_beam.radius_of_gyration_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/DamperBeam/properties/radius_of_gyration_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.discrete_beam.shear_stiffness_n' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/DamperBeam/properties/shear_stiffness_n' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elastomer' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elastomer' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elastomer.maxwell' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elastomer.maxwell[0]' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elastomer.maxwell[0].damping_n_s_per_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/damping_n_s_per_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elastomer.maxwell[0].stiffness_n_per_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/stiffness_n_per_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elastomer.maxwell[1]' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elastomer.maxwell[1].damping_n_s_per_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/damping_n_s_per_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elastomer.maxwell[1].stiffness_n_per_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/stiffness_n_per_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elastomer.static_stiffness_n_per_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/static_stiffness_n_per_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elastomer_temperature_c' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elastomer_temperature_c' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.elements_per_bay' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/elements_per_bay' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.lumped_mass_kg' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/lumped_mass_kg' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.maxwell_formulation' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/maxwell_formulation' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.maxwell_formulation.kind' }, values: { type: array, minItems: 1, maxItems: 1000, items: { anyOf: [ { $ref: '#/components/schemas/TrackSpec/properties/maxwell_formulation/oneOf/0/properties/kind' }, { $ref: '#/components/schemas/TrackSpec/properties/maxwell_formulation/oneOf/1/properties/kind' } ] } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.pad' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/pad' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.pads' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/pads' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.rail' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/rail' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.rail.area_m2' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/area_m2' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.rail.density_kg_m3' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/density_kg_m3' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.rail.loss_factor' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/loss_factor' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.rail.loss_model' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/loss_model' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.rail.loss_reference_hz' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/loss_reference_hz' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.rail.poisson' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/poisson' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.rail.second_moment_m4' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/second_moment_m4' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.rail.shear_coefficient' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/shear_coefficient' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.rail.youngs_modulus_pa' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/youngs_modulus_pa' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.sleeper_mass_kg' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/sleeper_mass_kg' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.sleeper_spacing_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/sleeper_spacing_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.tuning_hz' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/tuning_hz' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.two_frequency' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/two_frequency' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.two_frequency.masses_kg' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/masses_kg' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.two_frequency.masses_kg[0]' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/masses_kg/items' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.two_frequency.masses_kg[1]' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/masses_kg/items' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.two_frequency.position_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/position_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.two_frequency.tunings_hz' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/tunings_hz' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.two_frequency.tunings_hz[0]' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/tunings_hz/items' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'track.two_frequency.tunings_hz[1]' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/tunings_hz/items' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic.freight_share' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/FreightShare' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[0]' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[0].axles_per_train' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/axles_per_train' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[0].share' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/share' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[0].train' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/train' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[0].trains_per_day' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/trains_per_day' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[1]' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[1].axles_per_train' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/axles_per_train' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[1].share' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/share' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[1].train' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/train' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[1].trains_per_day' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/trains_per_day' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[2]' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[2].axles_per_train' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/axles_per_train' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[2].share' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/share' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[2].train' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/train' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'traffic[2].trains_per_day' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/trains_per_day' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.coefficient' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/coefficient' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.contact_width_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/contact_width_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.creepage' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/creepage' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.friction' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/friction' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.lateral_elements' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/lateral_elements' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.non_steady_element_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/non_steady_element_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.non_steady_offsets' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/non_steady_offsets' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.poisson' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/poisson' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.quadrature_step_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/quadrature_step_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.rail_density_kg_m3' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/rail_density_kg_m3' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.reference_length_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/reference_length_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.staggered_rows' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/staggered_rows' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.tangential' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/tangential' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.width_pressure' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/width_pressure' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear.youngs_modulus_pa' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear/properties/youngs_modulus_pa' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear_calibration' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear_calibration' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'wear_calibration.id' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/wear_calibration/properties/id' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'window' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/window' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'window.end_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/window/properties/end_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'window.start_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/window/properties/start_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, values], properties: { path: { const: 'window.taper_m' }, values: { type: array, minItems: 1, maxItems: 1000, items: { $ref: '#/components/schemas/JobSpec/properties/window/properties/taper_m' } }, range: { type: 'null' } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'contact_stiffness_n_per_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/contact_stiffness_n_per_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/contact_stiffness_n_per_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'modal.cutoff_hz' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/modal/properties/cutoff_hz' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/modal/properties/cutoff_hz' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'modal.reduction_cutoff_hz' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/modal/properties/reduction_cutoff_hz' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/modal/properties/reduction_cutoff_hz' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'passes_per_iteration' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/passes_per_iteration' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/passes_per_iteration' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'step_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/step_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/step_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.ballast.damping_n_s_per_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/SpringDamper/properties/damping_n_s_per_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/SpringDamper/properties/damping_n_s_per_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.ballast.stiffness_n_per_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/SpringDamper/properties/stiffness_n_per_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/SpringDamper/properties/stiffness_n_per_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.clip_length_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/clip_length_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/clip_length_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.continuous_beam.bending_stiffness_n_m2' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/bending_stiffness_n_m2' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/bending_stiffness_n_m2' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.continuous_beam.mass_per_length_kg_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/mass_per_length_kg_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/mass_per_length_kg_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.continuous_beam.radius_of_gyration_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/radius_of_gyration_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/radius_of_gyration_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.continuous_beam.shear_stiffness_n' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/shear_stiffness_n' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/shear_stiffness_n' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.discrete_beam.bending_stiffness_n_m2' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/bending_stiffness_n_m2' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/bending_stiffness_n_m2' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.discrete_beam.mass_per_length_kg_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/mass_per_length_kg_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/mass_per_length_kg_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.discrete_beam.radius_of_gyration_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/radius_of_gyration_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/radius_of_gyration_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.discrete_beam.shear_stiffness_n' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/shear_stiffness_n' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/DamperBeam/properties/shear_stiffness_n' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.elastomer.maxwell[0].damping_n_s_per_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/damping_n_s_per_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/damping_n_s_per_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.elastomer.maxwell[0].stiffness_n_per_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/stiffness_n_per_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/stiffness_n_per_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.elastomer.maxwell[1].damping_n_s_per_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/damping_n_s_per_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/damping_n_s_per_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.elastomer.maxwell[1].stiffness_n_per_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/stiffness_n_per_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/maxwell/items/properties/stiffness_n_per_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.elastomer.static_stiffness_n_per_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/static_stiffness_n_per_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer/properties/static_stiffness_n_per_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.elastomer_temperature_c' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer_temperature_c' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/elastomer_temperature_c' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.lumped_mass_kg' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/lumped_mass_kg' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/lumped_mass_kg' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.rail.area_m2' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/area_m2' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/area_m2' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.rail.density_kg_m3' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/density_kg_m3' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/density_kg_m3' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.rail.loss_factor' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/loss_factor' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/loss_factor' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.rail.loss_reference_hz' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/loss_reference_hz' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/loss_reference_hz' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.rail.poisson' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/poisson' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/poisson' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.rail.second_moment_m4' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/second_moment_m4' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/second_moment_m4' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.rail.shear_coefficient' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/shear_coefficient' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/shear_coefficient' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.rail.youngs_modulus_pa' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/youngs_modulus_pa' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/rail/properties/youngs_modulus_pa' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.sleeper_mass_kg' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/sleeper_mass_kg' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/sleeper_mass_kg' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.sleeper_spacing_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/sleeper_spacing_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/sleeper_spacing_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.tuning_hz' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/tuning_hz' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/tuning_hz' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.two_frequency.masses_kg[0]' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/masses_kg/items' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/masses_kg/items' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.two_frequency.masses_kg[1]' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/masses_kg/items' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/masses_kg/items' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.two_frequency.position_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/position_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/position_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.two_frequency.tunings_hz[0]' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/tunings_hz/items' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/tunings_hz/items' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'track.two_frequency.tunings_hz[1]' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/tunings_hz/items' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/TrackSpec/properties/two_frequency/properties/tunings_hz/items' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'traffic.freight_share' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/FreightShare' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/FreightShare' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'traffic[0].share' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/share' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/share' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'traffic[0].trains_per_day' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/trains_per_day' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/trains_per_day' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'traffic[1].share' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/share' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/share' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'traffic[1].trains_per_day' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/trains_per_day' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/trains_per_day' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'traffic[2].share' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/share' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/share' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'traffic[2].trains_per_day' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/trains_per_day' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/traffic/items/properties/trains_per_day' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.coefficient' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/coefficient' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/coefficient' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.contact_width_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/contact_width_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/contact_width_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.creepage' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/creepage' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/creepage' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.friction' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/friction' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/friction' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.lateral_elements' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/lateral_elements' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/lateral_elements' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.non_steady_element_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/non_steady_element_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/non_steady_element_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.non_steady_offsets' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/non_steady_offsets' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/non_steady_offsets' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.poisson' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/poisson' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/poisson' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.quadrature_step_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/quadrature_step_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/quadrature_step_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.rail_density_kg_m3' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/rail_density_kg_m3' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/rail_density_kg_m3' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'wear.youngs_modulus_pa' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/youngs_modulus_pa' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/wear/properties/youngs_modulus_pa' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'window.end_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/window/properties/end_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/window/properties/end_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'window.start_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/window/properties/start_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/window/properties/start_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        - { type: object, additionalProperties: false, required: [path, range], properties: { path: { const: 'window.taper_m' }, values: { type: 'null' }, range: { type: object, additionalProperties: false, required: [start, stop, steps], properties: { start: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/window/properties/taper_m' }, { type: number } ] }, stop: { allOf: [ { $ref: '#/components/schemas/JobSpec/properties/window/properties/taper_m' }, { type: number } ] }, steps: { $ref: '#/components/schemas/RangeSteps' }, scale: { type: string, enum: [linear, log] } } } } }
        # END per-path variants
    RangeSteps:
      description: The number of values a range makes (1 gives its start alone).
      type: integer
      minimum: 1
      maximum: 1000
    FreightShare:
      type: number
      minimum: 0
      maximum: 1
      description: |
        The freight share of the traffic's wheel passages, 0 to 1 (the path
        `traffic.freight_share` of a study axis, a baseline's `set` or an optimisation
        variable). Setting it to f gives the freight entries (trains named `freight`) f between
        them, in their own ratios, and scales every other entry so that they keep their ratios
        and sum to 1 − f: the default mix freight 0.44 / regional 0.22 / ICE 0.34 at f = 0.64 is
        0.64 / 0.141429 / 0.218571. A 422 naming the axis value and `traffic.freight_share` for
        a value outside 0 to 1, a traffic without a freight entry, a traffic given by trains per
        day (its shares are derived), or other trains whose shares are all 0 when f < 1.
    StudyPath:
      type: string
      description: |
        A field of the job spec by its JSON path (`track.tuning_hz`, `traffic[0].share`): the
        fields of the default spec and of its optional parts (a measured record, trains per
        day, a wear calibration). `initial_roughness.seed` is varied by `seeds`, not by an axis.
        `traffic.freight_share` is no field but the traffic mix as a whole (`FreightShare`):
        the freight entries get that share and the other trains keep their ratios.
      enum:
        - 'contact'
        - 'contact_stiffness_n_per_m'
        - 'initial_roughness'
        - 'initial_roughness.levels_db'
        - 'initial_roughness.measured'
        - 'initial_roughness.measured.mode'
        - 'initial_roughness.measured.record'
        - 'initial_roughness.spectrum'
        - 'iterations'
        - 'keep_profiles'
        - 'modal'
        - 'modal.cutoff_hz'
        - 'modal.reduction_cutoff_hz'
        - 'modal.residual_correction'
        - 'name'
        - 'passes_per_iteration'
        - 'step_m'
        - 'track'
        - 'track.ballast'
        - 'track.ballast.damping_n_s_per_m'
        - 'track.ballast.stiffness_n_per_m'
        - 'track.bays'
        - 'track.clip_length_m'
        - 'track.clip_model'
        - 'track.continuous_beam'
        - 'track.continuous_beam.bending_stiffness_n_m2'
        - 'track.continuous_beam.mass_per_length_kg_m'
        - 'track.continuous_beam.radius_of_gyration_m'
        - 'track.continuous_beam.shear_stiffness_n'
        - 'track.damper'
        - 'track.discrete_beam'
        - 'track.discrete_beam.bending_stiffness_n_m2'
        - 'track.discrete_beam.mass_per_length_kg_m'
        - 'track.discrete_beam.radius_of_gyration_m'
        - 'track.discrete_beam.shear_stiffness_n'
        - 'track.elastomer'
        - 'track.elastomer.maxwell'
        - 'track.elastomer.maxwell[0]'
        - 'track.elastomer.maxwell[0].damping_n_s_per_m'
        - 'track.elastomer.maxwell[0].stiffness_n_per_m'
        - 'track.elastomer.maxwell[1]'
        - 'track.elastomer.maxwell[1].damping_n_s_per_m'
        - 'track.elastomer.maxwell[1].stiffness_n_per_m'
        - 'track.elastomer.static_stiffness_n_per_m'
        - 'track.elastomer_temperature_c'
        - 'track.elements_per_bay'
        - 'track.lumped_mass_kg'
        - 'track.maxwell_formulation'
        - 'track.maxwell_formulation.kind'
        - 'track.pad'
        - 'track.pads'
        - 'track.rail'
        - 'track.rail.area_m2'
        - 'track.rail.density_kg_m3'
        - 'track.rail.loss_factor'
        - 'track.rail.loss_model'
        - 'track.rail.loss_reference_hz'
        - 'track.rail.poisson'
        - 'track.rail.second_moment_m4'
        - 'track.rail.shear_coefficient'
        - 'track.rail.youngs_modulus_pa'
        - 'track.sleeper_mass_kg'
        - 'track.sleeper_spacing_m'
        - 'track.tuning_hz'
        - 'track.two_frequency'
        - 'track.two_frequency.masses_kg'
        - 'track.two_frequency.masses_kg[0]'
        - 'track.two_frequency.masses_kg[1]'
        - 'track.two_frequency.position_m'
        - 'track.two_frequency.tunings_hz'
        - 'track.two_frequency.tunings_hz[0]'
        - 'track.two_frequency.tunings_hz[1]'
        - 'traffic'
        - 'traffic.freight_share'
        - 'traffic[0]'
        - 'traffic[0].axles_per_train'
        - 'traffic[0].share'
        - 'traffic[0].train'
        - 'traffic[0].trains_per_day'
        - 'traffic[1]'
        - 'traffic[1].axles_per_train'
        - 'traffic[1].share'
        - 'traffic[1].train'
        - 'traffic[1].trains_per_day'
        - 'traffic[2]'
        - 'traffic[2].axles_per_train'
        - 'traffic[2].share'
        - 'traffic[2].train'
        - 'traffic[2].trains_per_day'
        - 'wear'
        - 'wear.coefficient'
        - 'wear.contact_width_m'
        - 'wear.creepage'
        - 'wear.friction'
        - 'wear.lateral_elements'
        - 'wear.non_steady_element_m'
        - 'wear.non_steady_offsets'
        - 'wear.poisson'
        - 'wear.quadrature_step_m'
        - 'wear.rail_density_kg_m3'
        - 'wear.reference_length_m'
        - 'wear.staggered_rows'
        - 'wear.tangential'
        - 'wear.width_pressure'
        - 'wear.youngs_modulus_pa'
        - 'wear_calibration'
        - 'wear_calibration.id'
        - 'window'
        - 'window.end_m'
        - 'window.start_m'
        - 'window.taper_m'
    NumericStudyPath:
      type: string
      description: The numeric fields of the job spec, which an axis may vary over a `range`.
      enum:
        - 'contact_stiffness_n_per_m'
        - 'iterations'
        - 'modal.cutoff_hz'
        - 'modal.reduction_cutoff_hz'
        - 'passes_per_iteration'
        - 'step_m'
        - 'track.ballast.damping_n_s_per_m'
        - 'track.ballast.stiffness_n_per_m'
        - 'track.bays'
        - 'track.clip_length_m'
        - 'track.continuous_beam.bending_stiffness_n_m2'
        - 'track.continuous_beam.mass_per_length_kg_m'
        - 'track.continuous_beam.radius_of_gyration_m'
        - 'track.continuous_beam.shear_stiffness_n'
        - 'track.discrete_beam.bending_stiffness_n_m2'
        - 'track.discrete_beam.mass_per_length_kg_m'
        - 'track.discrete_beam.radius_of_gyration_m'
        - 'track.discrete_beam.shear_stiffness_n'
        - 'track.elastomer.maxwell[0].damping_n_s_per_m'
        - 'track.elastomer.maxwell[0].stiffness_n_per_m'
        - 'track.elastomer.maxwell[1].damping_n_s_per_m'
        - 'track.elastomer.maxwell[1].stiffness_n_per_m'
        - 'track.elastomer.static_stiffness_n_per_m'
        - 'track.elastomer_temperature_c'
        - 'track.elements_per_bay'
        - 'track.lumped_mass_kg'
        - 'track.rail.area_m2'
        - 'track.rail.density_kg_m3'
        - 'track.rail.loss_factor'
        - 'track.rail.loss_reference_hz'
        - 'track.rail.poisson'
        - 'track.rail.second_moment_m4'
        - 'track.rail.shear_coefficient'
        - 'track.rail.youngs_modulus_pa'
        - 'track.sleeper_mass_kg'
        - 'track.sleeper_spacing_m'
        - 'track.tuning_hz'
        - 'track.two_frequency.masses_kg[0]'
        - 'track.two_frequency.masses_kg[1]'
        - 'track.two_frequency.position_m'
        - 'track.two_frequency.tunings_hz[0]'
        - 'track.two_frequency.tunings_hz[1]'
        - 'traffic.freight_share'
        - 'traffic[0].axles_per_train'
        - 'traffic[0].share'
        - 'traffic[0].trains_per_day'
        - 'traffic[1].axles_per_train'
        - 'traffic[1].share'
        - 'traffic[1].trains_per_day'
        - 'traffic[2].axles_per_train'
        - 'traffic[2].share'
        - 'traffic[2].trains_per_day'
        - 'wear.coefficient'
        - 'wear.contact_width_m'
        - 'wear.creepage'
        - 'wear.friction'
        - 'wear.lateral_elements'
        - 'wear.non_steady_element_m'
        - 'wear.non_steady_offsets'
        - 'wear.poisson'
        - 'wear.quadrature_step_m'
        - 'wear.rail_density_kg_m3'
        - 'wear.youngs_modulus_pa'
        - 'window.end_m'
        - 'window.start_m'
        - 'window.taper_m'
    WholeNumberStudyPath:
      type: string
      description: The numeric fields of the job spec that take whole numbers (a JSON integer, `40`, not `40.0`).
      enum:
        - 'iterations'
        - 'track.bays'
        - 'track.elements_per_bay'
        - 'traffic[0].axles_per_train'
        - 'traffic[1].axles_per_train'
        - 'traffic[2].axles_per_train'
    RangeStudyPath:
      type: string
      description: The numeric fields an axis may vary over a `range` (whose values are floating-point numbers), that is `NumericStudyPath` without the whole-number fields (`WholeNumberStudyPath`).
      enum:
        - 'contact_stiffness_n_per_m'
        - 'modal.cutoff_hz'
        - 'modal.reduction_cutoff_hz'
        - 'passes_per_iteration'
        - 'step_m'
        - 'track.ballast.damping_n_s_per_m'
        - 'track.ballast.stiffness_n_per_m'
        - 'track.clip_length_m'
        - 'track.continuous_beam.bending_stiffness_n_m2'
        - 'track.continuous_beam.mass_per_length_kg_m'
        - 'track.continuous_beam.radius_of_gyration_m'
        - 'track.continuous_beam.shear_stiffness_n'
        - 'track.discrete_beam.bending_stiffness_n_m2'
        - 'track.discrete_beam.mass_per_length_kg_m'
        - 'track.discrete_beam.radius_of_gyration_m'
        - 'track.discrete_beam.shear_stiffness_n'
        - 'track.elastomer.maxwell[0].damping_n_s_per_m'
        - 'track.elastomer.maxwell[0].stiffness_n_per_m'
        - 'track.elastomer.maxwell[1].damping_n_s_per_m'
        - 'track.elastomer.maxwell[1].stiffness_n_per_m'
        - 'track.elastomer.static_stiffness_n_per_m'
        - 'track.elastomer_temperature_c'
        - 'track.lumped_mass_kg'
        - 'track.rail.area_m2'
        - 'track.rail.density_kg_m3'
        - 'track.rail.loss_factor'
        - 'track.rail.loss_reference_hz'
        - 'track.rail.poisson'
        - 'track.rail.second_moment_m4'
        - 'track.rail.shear_coefficient'
        - 'track.rail.youngs_modulus_pa'
        - 'track.sleeper_mass_kg'
        - 'track.sleeper_spacing_m'
        - 'track.tuning_hz'
        - 'track.two_frequency.masses_kg[0]'
        - 'track.two_frequency.masses_kg[1]'
        - 'track.two_frequency.position_m'
        - 'track.two_frequency.tunings_hz[0]'
        - 'track.two_frequency.tunings_hz[1]'
        - 'traffic.freight_share'
        - 'traffic[0].share'
        - 'traffic[0].trains_per_day'
        - 'traffic[1].share'
        - 'traffic[1].trains_per_day'
        - 'traffic[2].share'
        - 'traffic[2].trains_per_day'
        - 'wear.coefficient'
        - 'wear.contact_width_m'
        - 'wear.creepage'
        - 'wear.friction'
        - 'wear.lateral_elements'
        - 'wear.non_steady_element_m'
        - 'wear.non_steady_offsets'
        - 'wear.poisson'
        - 'wear.quadrature_step_m'
        - 'wear.rail_density_kg_m3'
        - 'wear.youngs_modulus_pa'
        - 'window.end_m'
        - 'window.start_m'
        - 'window.taper_m'
    OptimisationSpec:
      type: object
      additionalProperties: false
      required: [variables, objective, budget]
      properties:
        name: { type: string, maxLength: 200 }
        base:
          description: The base job spec (every field optional).
          allOf: [ { $ref: '#/components/schemas/JobSpec' } ]
        variables:
          type: array
          minItems: 1
          maxItems: 4
          items:
            type: object
            additionalProperties: false
            required: [path, min, max]
            description: |
              A field that takes whole numbers (`WholeNumberStudyPath`) needs `integer` true;
              min < max, both in the field's range (the alternatives below give each field's
              range; a log scale needs min > 0); every point of the box must make a valid job
              spec with the base (`step_m` must divide 0.5 mm, the window must fit the track, …).
            oneOf:
              - properties:
                  path: { enum: ['contact_stiffness_n_per_m'] }
                  min: { minimum: 10000000, maximum: 100000000000 }
                  max: { minimum: 10000000, maximum: 100000000000 }
              - properties:
                  path: { enum: ['iterations', 'traffic[0].axles_per_train', 'traffic[1].axles_per_train', 'traffic[2].axles_per_train'] }
                  min: { minimum: 1, maximum: 1000 }
                  max: { minimum: 1, maximum: 1000 }
              - properties:
                  path: { enum: ['modal.cutoff_hz'] }
                  min: { minimum: 500, maximum: 20000 }
                  max: { minimum: 500, maximum: 20000 }
              - properties:
                  path: { enum: ['modal.reduction_cutoff_hz'] }
                  min: { minimum: 500, maximum: 40000 }
                  max: { minimum: 500, maximum: 40000 }
              - properties:
                  path: { enum: ['passes_per_iteration'] }
                  min: { minimum: 1, maximum: 100000000 }
                  max: { minimum: 1, maximum: 100000000 }
              - properties:
                  path: { enum: ['step_m'] }
                  min: { minimum: 0.0001, maximum: 0.001 }
                  max: { minimum: 0.0001, maximum: 0.001 }
              - properties:
                  path: { enum: ['track.ballast.damping_n_s_per_m', 'track.continuous_beam.radius_of_gyration_m', 'track.discrete_beam.radius_of_gyration_m', 'track.two_frequency.position_m', 'window.taper_m'] }
                  min: { minimum: 0 }
                  max: { minimum: 0 }
              - properties:
                  path: { enum: ['track.ballast.stiffness_n_per_m', 'track.clip_length_m', 'track.continuous_beam.bending_stiffness_n_m2', 'track.continuous_beam.mass_per_length_kg_m', 'track.continuous_beam.shear_stiffness_n', 'track.discrete_beam.bending_stiffness_n_m2', 'track.discrete_beam.mass_per_length_kg_m', 'track.discrete_beam.shear_stiffness_n', 'track.elastomer.maxwell[0].damping_n_s_per_m', 'track.elastomer.maxwell[0].stiffness_n_per_m', 'track.elastomer.maxwell[1].damping_n_s_per_m', 'track.elastomer.maxwell[1].stiffness_n_per_m', 'track.elastomer.static_stiffness_n_per_m', 'track.lumped_mass_kg', 'track.rail.area_m2', 'track.rail.density_kg_m3', 'track.rail.loss_reference_hz', 'track.rail.second_moment_m4', 'track.rail.shear_coefficient', 'track.rail.youngs_modulus_pa', 'track.sleeper_mass_kg', 'wear.rail_density_kg_m3', 'wear.youngs_modulus_pa'] }
                  min: { exclusiveMinimum: 0 }
                  max: { exclusiveMinimum: 0 }
              - properties:
                  path: { enum: ['track.bays'] }
                  min: { minimum: 20, maximum: 400 }
                  max: { minimum: 20, maximum: 400 }
              - properties:
                  path: { enum: ['track.elastomer_temperature_c'] }
                  min: { minimum: -40, maximum: 60 }
                  max: { minimum: -40, maximum: 60 }
              - properties:
                  path: { enum: ['track.elements_per_bay'] }
                  min: { minimum: 2, maximum: 16 }
                  max: { minimum: 2, maximum: 16 }
              - properties:
                  path: { enum: ['track.rail.loss_factor', 'traffic.freight_share', 'traffic[0].share', 'traffic[1].share', 'traffic[2].share'] }
                  min: { minimum: 0, maximum: 1 }
                  max: { minimum: 0, maximum: 1 }
              - properties:
                  path: { enum: ['track.rail.poisson', 'wear.poisson'] }
                  min: { minimum: 0, maximum: 0.49 }
                  max: { minimum: 0, maximum: 0.49 }
              - properties:
                  path: { enum: ['track.sleeper_spacing_m'] }
                  min: { minimum: 0.1, maximum: 2 }
                  max: { minimum: 0.1, maximum: 2 }
              - properties:
                  path: { enum: ['track.tuning_hz', 'track.two_frequency.tunings_hz[0]', 'track.two_frequency.tunings_hz[1]'] }
                  min: { minimum: 100, maximum: 5000 }
                  max: { minimum: 100, maximum: 5000 }
              - properties:
                  path: { enum: ['track.two_frequency.masses_kg[0]', 'track.two_frequency.masses_kg[1]'] }
                  min: { minimum: 0.1, maximum: 100 }
                  max: { minimum: 0.1, maximum: 100 }
              - properties:
                  path: { enum: ['traffic[0].trains_per_day', 'traffic[1].trains_per_day', 'traffic[2].trains_per_day'] }
                  min: { minimum: 0, maximum: 10000 }
                  max: { minimum: 0, maximum: 10000 }
              - properties:
                  path: { enum: ['wear.coefficient'] }
                  min: { minimum: 0, maximum: 0.000001 }
                  max: { minimum: 0, maximum: 0.000001 }
              - properties:
                  path: { enum: ['wear.contact_width_m'] }
                  min: { minimum: 0.001, maximum: 0.05 }
                  max: { minimum: 0.001, maximum: 0.05 }
              - properties:
                  path: { enum: ['wear.creepage'] }
                  min: { minimum: 0, maximum: 0.1 }
                  max: { minimum: 0, maximum: 0.1 }
              - properties:
                  path: { enum: ['wear.friction'] }
                  min: { minimum: 0.01, maximum: 1 }
                  max: { minimum: 0.01, maximum: 1 }
              - properties:
                  path: { enum: ['wear.quadrature_step_m'] }
                  min: { minimum: 0.000001, maximum: 0.001 }
                  max: { minimum: 0.000001, maximum: 0.001 }
              - properties:
                  path: { enum: ['wear.non_steady_element_m'] }
                  min: { minimum: 0.000125, maximum: 0.0005 }
                  max: { minimum: 0.000125, maximum: 0.0005 }
              - properties:
                  path: { enum: ['window.end_m'] }
                  min: { minimum: 5.3 }
                  max: { minimum: 5.3 }
              - properties:
                  path: { enum: ['window.start_m'] }
                  min: { minimum: 4.8 }
                  max: { minimum: 4.8 }
            if:
              properties: { path: { $ref: '#/components/schemas/WholeNumberStudyPath' } }
            then:
              required: [integer]
              properties: { integer: { const: true } }
            else:
              if:
                required: [scale]
                properties: { scale: { const: log } }
              then:
                properties: { min: { exclusiveMinimum: 0 } }
            properties:
              path: { $ref: '#/components/schemas/NumericStudyPath' }
              min: { type: number, description: Lower bound in the field's unit. }
              max: { type: number, description: Upper bound (> min) in the field's unit. }
              scale: { type: string, enum: [linear, log] }
              integer: { type: boolean }
        objective:
          type: object
          additionalProperties: false
          required: [metric]
          properties:
            metric: { $ref: '#/components/schemas/OptimisationMetric' }
            direction: { type: [string, 'null'], enum: [minimise, maximise, null] }
        constraints:
          type: array
          items:
            type: object
            additionalProperties: false
            description: Exactly one of `metric` and `field`; at least one of `min` and `max` (min ≤ max); a field constraint some point of the box meets.
            allOf:
              - oneOf:
                  - allOf: [ { required: [metric], properties: { metric: { not: { type: 'null' } } } }, { not: { required: [field], properties: { field: { not: { type: 'null' } } } } } ]
                  - allOf: [ { required: [field], properties: { field: { not: { type: 'null' } } } }, { not: { required: [metric], properties: { metric: { not: { type: 'null' } } } } } ]
              - anyOf:
                  - { required: [min], properties: { min: { not: { type: 'null' } } } }
                  - { required: [max], properties: { max: { not: { type: 'null' } } } }
            properties:
              metric: { oneOf: [ { type: 'null' }, { $ref: '#/components/schemas/OptimisationMetric' } ] }
              field: { oneOf: [ { type: 'null' }, { $ref: '#/components/schemas/NumericStudyPath' } ] }
              min: { type: [number, 'null'] }
              max: { type: [number, 'null'] }
        seeds:
          oneOf:
            - { type: 'null' }
            - { type: integer, minimum: 1, maximum: 100 }
            - { type: array, minItems: 1, maxItems: 100, items: { type: integer, minimum: 0, maximum: 18446744073709551615 } }
        budget:
          type: integer
          minimum: 1
          maximum: 400
          description: Evaluations; budget × seeds at most `--max-study-runs` (default 400, the maximum given here) and at most 1000.
        swarm: { type: [integer, 'null'], minimum: 2, maximum: 64 }
        search_seed: { type: integer, minimum: 0, maximum: 18446744073709551615 }
        algorithm: { type: string, enum: [particle_swarm, nelder_mead] }
        baseline:
          type: [object, 'null']
          additionalProperties: false
          required: [set]
          properties:
            set:
              type: object
              description: Fields of the optimum's spec to override for the baseline, by path.
              propertyNames: { $ref: '#/components/schemas/StudyPath' }
        reference_grid: { type: boolean }
        robust:
          description: 'As a study''s `robust`: every evaluation runs each condition on each seed, and the objective and the metric constraints are the statistic over the conditions, seed by seed, then the mean over the seeds. Budget × seeds × (1 + conditions) at most `--max-study-runs`.'
          allOf: [ { $ref: '#/components/schemas/RobustSpec' } ]
    OptimisationMetric:
      description: A study results column (docs/optimise.md) of the base spec's traffic; a per-train column names a train's label (`pp_band_growth_per_pass.freight`, `noise_passby_at_fitting_dba.freight` with the default traffic); `days_to_limit`, `noise_day_at_fitting_dba`, `noise_day_after_dba` and `days_to_noise_plus_3_db` need trains per day.
      anyOf:
        - type: string
          enum: [peak_growth_per_pass, peak_growth_band_m, peak_corrugation_growth_per_pass, final_exceedance_db, passes_to_limit, days_to_limit, decay_rate_500_2000_db_per_m, noise_day_at_fitting_dba, noise_day_after_dba, days_to_noise_plus_3_db, pp_band_growth_per_pass.freight, pp_band_growth_per_pass.regional, pp_band_growth_per_pass.ice, pp_band_force_db.freight, pp_band_force_db.regional, pp_band_force_db.ice, noise_passby_at_fitting_dba.freight, noise_passby_at_fitting_dba.regional, noise_passby_at_fitting_dba.ice, noise_passby_after_dba.freight, noise_passby_after_dba.regional, noise_passby_after_dba.ice]
        - { type: string, pattern: '^(pp_band_growth_per_pass|pp_band_force_db|noise_passby_at_fitting_dba|noise_passby_after_dba)\.[\s\S]{1,50}$' }
    Evaluation:
      type: object
      required: [index, generation, variables, objective, objective_per_seed, constraints, violation, feasible, cost]
      properties:
        index: { type: integer, minimum: 0 }
        generation: { type: integer, minimum: 0 }
        variables: { type: array, items: { type: number } }
        objective: { type: [number, 'null'] }
        objective_per_seed: { type: array, items: { type: [number, 'null'] } }
        constraints: { type: array, items: { type: [number, 'null'] } }
        violation: { type: [number, 'null'], description: 'Total normalised violation (0: all met; null: infinite, a constraint had no value).' }
        feasible: { type: boolean }
        cost: { type: [number, 'null'], description: 'The search''s cost of the point (null: infinite).' }
        problem: { type: string }
    Optimisation:
      type: object
      required: [id, name, status, cancel_requested, progress, algorithm, variables, objective, objective_unit, direction, seeds, best, created_at, updated_at, links]
      properties:
        id: { type: string }
        name: { type: string }
        status: { type: string, enum: [queued, running, succeeded, failed, cancelled] }
        cancel_requested: { type: boolean }
        progress:
          type: object
          required: [evaluations, budget, fraction, batches]
          properties:
            evaluations: { type: integer, minimum: 0 }
            budget: { type: integer, minimum: 1 }
            fraction: { type: number, minimum: 0, maximum: 1 }
            batches: { type: integer, minimum: 0 }
            batch:
              type: object
              required: [study, iterations_done, iterations, fraction]
              properties:
                study: { type: string }
                iterations_done: { type: integer, minimum: 0 }
                iterations: { type: integer, minimum: 0 }
                fraction: { type: number, minimum: 0, maximum: 1 }
        algorithm: { type: string }
        variables: { type: array, items: { type: string } }
        objective: { type: string }
        objective_unit: { type: string }
        direction: { type: string, enum: [minimise, maximise] }
        seeds: { type: array, items: { type: integer, minimum: 0, maximum: 18446744073709551615 } }
        best:
          oneOf:
            - { type: 'null' }
            - { $ref: '#/components/schemas/Evaluation' }
        evaluations: { type: array, items: { $ref: '#/components/schemas/Evaluation' } }
        convergence: { type: array, items: { type: [number, 'null'] } }
        error: { type: string }
        created_at: { type: string }
        updated_at: { type: string }
        finished_at: { type: string }
        links:
          type: object
          required: [self, result, csv, events, convergence_chart, variable_charts, studies]
          properties:
            self: { type: string }
            result: { type: string }
            csv: { type: string }
            events: { type: string }
            convergence_chart: { type: string }
            variable_charts: { type: array, items: { type: string } }
            studies: { type: array, items: { type: string } }
        spec: { type: object }
    OptimisationPage:
      type: object
      required: [items, next_cursor]
      properties:
        items: { type: array, items: { $ref: '#/components/schemas/Optimisation' } }
        next_cursor: { type: [string, 'null'] }
    OptimisationResult:
      type: object
      required: [name, algorithm, variables, objective, objective_unit, direction, constraints, seeds, budget, swarm, generations, stopped, cache_hits, evaluations, best, convergence]
      properties:
        name: { type: string }
        algorithm: { type: string }
        variables: { type: array, items: { type: string } }
        scales: { type: array, items: { type: string, enum: [linear, log] } }
        objective: { type: string }
        objective_unit: { type: string }
        direction: { type: string, enum: [minimise, maximise] }
        constraints: { type: array, items: { type: object } }
        seeds: { type: array, items: { type: integer, minimum: 0, maximum: 18446744073709551615 } }
        budget: { type: integer, minimum: 1 }
        swarm: { type: integer, minimum: 1 }
        generations: { type: integer, minimum: 0 }
        stopped: { type: string }
        cache_hits: { type: integer, minimum: 0 }
        evaluations: { type: array, items: { $ref: '#/components/schemas/Evaluation' } }
        best: { type: [integer, 'null'], minimum: 0 }
        convergence: { type: array, items: { type: [number, 'null'] } }
        comparison: { type: object, description: 'The optimum against its baseline (`baseline`) and the equal-budget grid (`grid`), each paired by seed with a 95 % Student-t interval (docs/optimise.md).' }
    StudyProgress:
      type: object
      required: [runs, jobs, by_status, iterations_done, iterations, fraction]
      properties:
        runs: { type: integer, minimum: 0 }
        jobs: { type: integer, minimum: 0 }
        by_status: { type: object, additionalProperties: { type: integer, minimum: 0 } }
        iterations_done: { type: integer, minimum: 0 }
        iterations: { type: integer, minimum: 0 }
        fraction: { type: number, minimum: 0, maximum: 1 }
    Study:
      type: object
      required: [id, name, status, progress, points, created_at, links]
      properties:
        id: { type: string }
        name: { type: string }
        status: { type: string, enum: [queued, running, succeeded, failed, cancelled] }
        progress: { $ref: '#/components/schemas/StudyProgress' }
        points:
          type: array
          items:
            type: object
            required: [index, values, baseline, baseline_point]
            properties:
              index: { type: integer, minimum: 0 }
              values: { type: array, items: {} }
              baseline: { type: boolean }
              baseline_point: { type: [integer, 'null'], minimum: 0 }
              condition:
                type: object
                description: In a robust study, a point that runs one condition of a design (the design's index and the condition's in the results' `robust.conditions`).
                required: [design, condition]
                properties:
                  design: { type: integer, minimum: 0 }
                  condition: { type: integer, minimum: 0 }
        created_at: { type: string }
        links:
          type: object
          required: [self, results, events, jobs]
          properties:
            self: { type: string }
            results: { type: string }
            events: { type: string }
            jobs: { type: array, items: { type: string } }
            optimisation: { type: string, description: The optimisation this study is a batch of. }
        spec: { type: object }
    StudyPage:
      type: object
      required: [items, next_cursor]
      properties:
        items: { type: array, items: { $ref: '#/components/schemas/Study' } }
        next_cursor: { type: [string, 'null'] }
    StudyEvent:
      type: object
      required: [event, data]
      properties:
        event: { type: string, enum: [progress, end] }
        id: { type: string, pattern: '^[0-9]+$' }
        data: { type: string, contentMediaType: application/json }
        retry: { type: integer, minimum: 0 }
    Stat:
      type: [object, 'null']
      required: [n, mean, sd, min, max]
      properties:
        n: { type: integer, minimum: 1 }
        mean: { type: number }
        sd: { type: number, minimum: 0 }
        min: { type: number }
        max: { type: number }
    StudyResults:
      type: object
      required: [axes, seeds, columns, rows, best]
      properties:
        axes: { type: array, items: { type: string } }
        seeds: { type: array, items: { type: integer, minimum: 0, maximum: 18446744073709551615 } }
        columns:
          type: array
          description: '[name, unit, better, kind] per metric; better is `lower` or `higher`; kind is `seeded` (mean over the seeds, compared paired), `deterministic` (the same for every seed: no interval) or `band` (a band by its nominal wavelength: the mode over the seeds, not averaged, compared or ranked).'
          items:
            type: array
            minItems: 4
            maxItems: 4
            prefixItems:
              - { type: string }
              - { type: string }
              - { type: string, enum: [lower, higher] }
              - { type: string, enum: [seeded, deterministic, band] }
            items: { type: string }
        rows:
          type: array
          items:
            type: object
            required: [point, values, baseline, baseline_point, succeeded, runs, problems, passes_to_limit_extrapolated, extrapolated_seeds, track, metrics]
            properties:
              point: { type: integer, minimum: 0 }
              values: { type: array, items: {} }
              baseline: { type: boolean }
              baseline_point: { type: [integer, 'null'], minimum: 0 }
              succeeded: { type: integer, minimum: 0 }
              runs: { type: integer, minimum: 0 }
              problems: { type: array, items: { type: string } }
              passes_to_limit_extrapolated: { type: boolean, description: 'Whether any succeeded run''s passages to the limit are extrapolated.' }
              extrapolated_seeds: { type: integer, minimum: 0, description: 'How many of the succeeded runs'' passages to the limit are extrapolated at the last growth rates.' }
              track:
                type: object
                properties:
                  pinned_pinned_hz: { type: [number, 'null'] }
                  pinned_pinned_level_db: { type: [number, 'null'] }
                  pinned_pinned_depth_db: { type: [number, 'null'] }
                  undamped_pinned_pinned_hz: { type: [number, 'null'] }
                  trains: { type: array, items: { type: array, items: {} } }
                  absorber_natural_frequency_hz: { type: [number, 'null'], description: 'The actual tuning: natural frequency of one bay''s absorber mass on its elastomer (rigid rail), Hz.' }
                  decay_rate_500_2000_db_per_m: { type: [number, 'null'] }
                  decay_rate_db_per_m: { type: array, items: { type: [number, 'null'] }, description: 'Decay rate per one-third-octave band 100–5000 Hz, dB/m.' }
                  wheel_passages_per_day: { type: number, description: 'Wheel passages a day of the point''s traffic, when it gives trains per day (the results then have a days_to_limit column).' }
              metrics:
                type: array
                items:
                  type: object
                  description: One metric at the point, every value in the column's unit.
                  required: [stat, mode, by_seed, difference, paired, extrapolated]
                  properties:
                    stat: { $ref: '#/components/schemas/Stat' }
                    mode:
                      type: [object, 'null']
                      description: For a band metric (its stat is null), the band most seeds have; ties go to the longest wavelength.
                      required: [value, seeds, of]
                      properties:
                        value: { type: number, description: The band's nominal wavelength, m. }
                        seeds: { type: integer, minimum: 1, description: How many seeds peak there. }
                        of: { type: integer, minimum: 1, description: How many seeds have a value. }
                    by_seed:
                      type: array
                      description: Each seed's value in `seeds` order; null where the run did not succeed or gave no value.
                      items: { type: [number, 'null'] }
                    difference: { type: [number, 'null'], description: 'Mean minus the baseline''s mean, each over its own seeds (exact for a deterministic metric); null for a baseline row and a band metric.' }
                    paired:
                      type: [object, 'null']
                      description: 'The paired comparison with the baseline point (this − baseline) over the seeds both ran; null for a baseline row, a deterministic or band metric, or no common seed.'
                      required: [pairs, mean, sd, interval, called]
                      properties:
                        pairs: { type: integer, minimum: 1, description: Seeds whose runs succeeded at both points. }
                        mean: { type: number, description: Mean of the per-seed differences. }
                        sd: { type: number, minimum: 0, description: Their sample standard deviation (n − 1). }
                        interval:
                          type: [array, 'null']
                          description: 'The 95 % interval [low, high] of the mean difference (Student t, pairs − 1 degrees of freedom); null with fewer than two pairs.'
                          minItems: 2
                          maxItems: 2
                          items: { type: number }
                        called: { type: boolean, description: Whether the interval excludes zero. }
                    extrapolated: { type: [integer, 'null'], minimum: 0, description: 'For passages and days to the limit, how many of the seeds with a value are extrapolated; null for other metrics.' }
              robust:
                type: array
                description: In a robust study, each column's robust value over the conditions, in column order (`metrics` are then the nominal design's, 20 °C and the nominal part).
                items: { $ref: '#/components/schemas/RobustCell' }
        robust: { $ref: '#/components/schemas/RobustResults' }
        best:
          type: array
          description: The best non-baseline point of every ranked metric (band metrics are not ranked), in column order.
          items:
            type: object
            required: [metric, better, point, mean, tied]
            properties:
              metric: { type: string }
              better: { type: string, enum: [lower, higher] }
              point: { type: [integer, 'null'], minimum: 0 }
              mean: { type: [number, 'null'] }
              tied:
                type: array
                description: 'The other points that cannot be told apart from the best: their paired difference from it is not called (for a deterministic metric: the same value).'
                items: { type: integer, minimum: 0 }
    Problem:
      type: object
      required: [type, title, status, detail]
      properties:
        type: { type: string, description: 'A URI naming the problem type (urn:railwear:problem:…).' }
        title: { type: string }
        status: { type: integer, minimum: 400, maximum: 599 }
        detail: { type: string }
        field:
          type: string
          description: For 422 validation problems, the JSON path of the field (e.g. `traffic[1].share`; empty for the whole document); for a bad uploaded file `line L, column C`.
        line: { type: integer, minimum: 1, description: For a bad uploaded file, the 1-based line. }
        column: { type: integer, minimum: 0, description: For a bad uploaded file, the 1-based column (field). }
    JobEvent:
      description: |
        One Server-Sent Event of `GET /v1/jobs/{id}/events`, as a client parses it: `event`,
        `data` (the text of its data lines) and `id` where one was sent (a client may carry an
        earlier `id` over). `data` is JSON except in the `error` event.
      oneOf:
        - $ref: '#/components/schemas/IterationEvent'
        - $ref: '#/components/schemas/EndEvent'
        - $ref: '#/components/schemas/ErrorEvent'
    IterationEvent:
      type: object
      description: A stored iteration; `id` is its number (resume with `Last-Event-ID`).
      required: [event, id, data]
      properties:
        event: { type: string, const: iteration }
        id: { type: string, pattern: '^[0-9]+$' }
        data:
          type: string
          contentMediaType: application/json
          contentSchema: { $ref: '#/components/schemas/IterationSummary' }
        retry: { type: integer, minimum: 0 }
    EndEvent:
      type: object
      description: The job is finished (`data` = the final job) or was deleted; the stream closes.
      required: [event, data]
      properties:
        event: { type: string, const: end }
        id: { type: string, pattern: '^[0-9]+$' }
        data:
          type: string
          contentMediaType: application/json
          contentSchema:
            anyOf:
              - { $ref: '#/components/schemas/Job' }
              - type: object
                required: [deleted]
                properties:
                  deleted: { type: boolean, const: true }
        retry: { type: integer, minimum: 0 }
    ErrorEvent:
      type: object
      description: An event that could not be serialised; `data` is a plain message.
      required: [event, data]
      properties:
        event: { type: string, const: error }
        id: { type: string, pattern: '^[0-9]+$' }
        data: { type: string }
        retry: { type: integer, minimum: 0 }
    JobStatus:
      type: string
      enum: [queued, running, succeeded, failed, cancelled]
    SpringDamper:
      type: object
      additionalProperties: false
      required: [stiffness_n_per_m, damping_n_s_per_m]
      properties:
        stiffness_n_per_m: { type: number, exclusiveMinimum: 0 }
        damping_n_s_per_m: { type: number, minimum: 0 }
    DamperBeam:
      type: object
      additionalProperties: false
      required: [mass_per_length_kg_m, bending_stiffness_n_m2, shear_stiffness_n, radius_of_gyration_m]
      properties:
        mass_per_length_kg_m: { type: number, exclusiveMinimum: 0 }
        bending_stiffness_n_m2: { type: number, exclusiveMinimum: 0 }
        shear_stiffness_n: { type: number, exclusiveMinimum: 0 }
        radius_of_gyration_m: { type: number, minimum: 0 }
    TrackSpec:
      type: object
      additionalProperties: false
      description: |
        The track (every field optional; defaults are the paper's track with soft pads and no
        damper, `railwear spec --example`). Its model must also fit the service's
        `--max-track-dofs` (default 2000 degrees of freedom, growing with `bays` ×
        `elements_per_bay`), else a 422 naming `track`; a damper layout that does not fit the
        track is a 422 naming `track` too.
      properties:
        pads: { type: string, enum: [soft, stiff] }
        damper: { type: string, enum: [none, lumped_mass, discrete_beam, continuous_beam, two_frequency] }
        pad:
          description: An explicit pad (overrides `pads`; null for the preset).
          oneOf:
            - { type: 'null' }
            - { $ref: '#/components/schemas/SpringDamper' }
        rail:
          type: object
          additionalProperties: false
          properties:
            youngs_modulus_pa: { type: number, exclusiveMinimum: 0 }
            poisson: { type: number, minimum: 0, maximum: 0.49 }
            shear_coefficient: { type: number, exclusiveMinimum: 0 }
            density_kg_m3: { type: number, exclusiveMinimum: 0 }
            area_m2: { type: number, exclusiveMinimum: 0 }
            second_moment_m4: { type: number, exclusiveMinimum: 0 }
            loss_factor: { type: number, minimum: 0, maximum: 1 }
            loss_reference_hz: { type: number, exclusiveMinimum: 0 }
            loss_model:
              type: string
              enum: [constant, stiffness_proportional]
              description: How `loss_factor` enters (docs/model.md §1.4) — `constant` (default; exact in frequency-domain solves, per-mode damping of the modal basis in the time domain) or `stiffness_proportional` (viscous β K_r, a loss factor `loss_factor`·f/`loss_reference_hz`).
        sleeper_spacing_m: { type: number, minimum: 0.1, maximum: 2 }
        bays: { type: integer, minimum: 20, maximum: 400 }
        elements_per_bay: { type: integer, minimum: 2, maximum: 16, multipleOf: 2 }
        sleeper_mass_kg: { type: number, exclusiveMinimum: 0 }
        clip_length_m: { type: number, minimum: 0, maximum: 2, default: 0.3, description: 'Length of rail a lumped or two-frequency absorber is clipped over, m (0 to the sleeper spacing and inside the bay; 0 = on one rail node; default 0.3 m, what a clip-on product spans); its mass and elastomer are shared by the rail nodes it covers (docs/model.md §2.2).' }
        clip_model: { type: string, enum: [rigid_block, shares], default: rigid_block, description: 'How a clipped absorber moves on its clip (docs/model.md §2.2): `rigid_block` (the default since 2026-12-25), one rigid block per absorber mass heaving (on the Maxwell elastomer) and pitching (on a Kelvin–Voigt element at its tuning) on its elastomer spread along the clip, or `shares` (the default before), the mass and elastomer shared among the rail nodes the clip covers, each share on its own.' }
        elastomer_temperature_c: { type: number, minimum: -40, maximum: 60, default: 20, description: 'Temperature of the absorber elastomer, °C (−40 to 60; default 20 °C, the reference temperature its constants and `tuning_hz` hold at, where nothing changes). The tuned elastomer is shifted to it by time–temperature superposition: every Maxwell relaxation time × a_T (WLF, log₁₀ a_T = −C₁ (T − 20)/(C₂ + T − 20), C₁ = 8.985, C₂ = 192.15 K, a butyl-type compound from Ferry''s polyisobutylene constants) and the static stiffness × T/T_ref in kelvin (docs/model.md §2.4). Colder is stiffer, warmer softer: the 18 kg lumped absorber is at 1027 Hz at 20 °C, 1143 Hz at 0 °C and 880 Hz at 40 °C, its loss factor 0.35 at 20 °C but 0.11 at 0 °C. Out of range: a 422 naming `track.elastomer_temperature_c`.' }
        ballast: { $ref: '#/components/schemas/SpringDamper' }
        elastomer:
          type: object
          additionalProperties: false
          properties:
            static_stiffness_n_per_m: { type: number, exclusiveMinimum: 0 }
            maxwell:
              type: array
              minItems: 2
              maxItems: 2
              items:
                type: object
                additionalProperties: false
                required: [stiffness_n_per_m, damping_n_s_per_m]
                properties:
                  stiffness_n_per_m: { type: number, exclusiveMinimum: 0 }
                  damping_n_s_per_m: { type: number, exclusiveMinimum: 0 }
        tuning_hz:
          type: [number, 'null']
          minimum: 100
          maximum: 5000
          description: Tuning of the damper, Hz (null, the canonical constants; must be null for `two_frequency`).
        lumped_mass_kg: { type: number, exclusiveMinimum: 0 }
        discrete_beam: { $ref: '#/components/schemas/DamperBeam' }
        continuous_beam: { $ref: '#/components/schemas/DamperBeam' }
        two_frequency:
          type: object
          additionalProperties: false
          properties:
            masses_kg: { type: array, minItems: 2, maxItems: 2, items: { type: number, minimum: 0.1, maximum: 100 } }
            tunings_hz: { type: array, minItems: 2, maxItems: 2, items: { type: number, minimum: 100, maximum: 5000 } }
            position_m: { type: number, minimum: 0 }
        maxwell_formulation:
          oneOf:
            - type: object
              additionalProperties: false
              required: [kind]
              properties: { kind: { const: first_order } }
            - type: object
              additionalProperties: false
              required: [kind, mass_per_bay_kg]
              properties:
                kind: { const: internal_mass }
                mass_per_bay_kg: { type: number, minimum: 0.0001, maximum: 10 }
      if:
        required: [damper]
        properties: { damper: { const: two_frequency } }
      then:
        properties: { tuning_hz: { type: 'null' } }
    JobSpec:
      type: object
      description: |
        A job: track, traffic, iterations and model choices. Every field is optional and
        unknown fields are refused (422, naming the path). The main fields are listed; the
        nested objects follow `railwear spec` and the engine's `JobSpec` documentation.
      additionalProperties: false
      properties:
        name: { type: string, maxLength: 200 }
        track: { $ref: '#/components/schemas/TrackSpec' }
        traffic:
          type: array
          minItems: 1
          maxItems: 10
          description: |
            Either every entry gives `trains_per_day` (its `share` is then derived and may be
            left out) or none does (then every entry gives its `share`, the shares summing
            to 1). Labels (default: the train's name) must be distinct.
          oneOf:
            - items: { required: [trains_per_day], properties: { trains_per_day: { not: { type: 'null' } } } }
            - items:
                allOf:
                  - { required: [share], properties: { share: { not: { type: 'null' } } } }
                  - not: { required: [trains_per_day], properties: { trains_per_day: { not: { type: 'null' } } } }
          items:
            type: object
            additionalProperties: false
            required: [train]
            properties:
              train:
                description: One of the paper's trains by name, or a custom one (its Table-1 fields).
                oneOf:
                  - { type: string, enum: [freight, regional, ice] }
                  - type: object
                    additionalProperties: false
                    required: [speed_m_s, unsprung_mass_kg, static_load_n, wheel_spacing_m]
                    properties:
                      speed_m_s: { type: number, minimum: 1, maximum: 150, description: 'Speed, m/s.' }
                      unsprung_mass_kg: { type: number, minimum: 10, maximum: 10000, description: 'Unsprung mass per wheel, kg.' }
                      static_load_n: { type: number, minimum: 1000, maximum: 500000, description: 'Static wheel load, N.' }
                      wheel_spacing_m: { type: number, minimum: 0.5, maximum: 5, description: 'Distance between the two wheels on the rail, m.' }
                      wheel_radius_m: { type: number, minimum: 0.2, maximum: 1, default: 0.46, description: 'Wheel rolling radius, m.' }
              share:
                type: [number, 'null']
                minimum: 0
                maximum: 1
                description: Share of the wheel passages (the shares sum to 1). Required unless every entry gives `trains_per_day`; then derived (trains per day × axles over the total).
              trains_per_day:
                type: [number, 'null']
                minimum: 0
                maximum: 10000
                description: Trains of this entry a day (every entry or none). Outputs that count passages to the ISO 3095 limit then also give days.
              axles_per_train:
                type: [integer, 'null']
                minimum: 1
                maximum: 1000
                description: 'Axles per train, one wheel passage each (default freight 100, regional 8, ice 32; required for a custom train).'
              label: { type: [string, 'null'], minLength: 1, maxLength: 50 }
        iterations:
          type: integer
          minimum: 1
          maximum: 1000
          description: At most `--max-iterations` (default 1000, the maximum given here); the engine allows 10000, a service started with a higher cap accepts up to it.
        passes_per_iteration: { type: number, minimum: 1, maximum: 100000000 }
        initial_roughness:
          type: object
          additionalProperties: false
          description: |
            `spectrum`, `levels_db`, `seed`, and optionally `measured: {record, mode}`: a stored
            roughness record (`/v1/roughness/{id}`) to start from, mode `spectrum` (default: its
            levels with the job's seeded phases) or `profile` (its processed profile over the
            result window). The service fills in `measured.data` from the record at submission.
            Not both `levels_db` and `measured`.
          not:
            required: [levels_db, measured]
            properties: { levels_db: { type: array }, measured: { type: object } }
          properties:
            spectrum: { type: string, enum: [iso3095_minus5db] }
            levels_db:
              type: [array, 'null']
              description: 20 band levels, dB re 1 µm, 0.25 m to 0.00315 m.
              minItems: 20
              maxItems: 20
              items: { type: number, minimum: -60, maximum: 40 }
            seed: { type: integer, minimum: 0, maximum: 18446744073709551615 }
            measured:
              type: [object, 'null']
              additionalProperties: false
              required: [record]
              properties:
                record: { type: string, minLength: 1, maxLength: 64, description: Id of a stored roughness record. }
                mode: { type: string, enum: [spectrum, profile] }
                data:
                  type: [object, 'null']
                  description: Filled in by the service from the record; leave it out.
                  additionalProperties: false
                  required: [record, levels_db]
                  properties:
                    record: { type: string }
                    levels_db: { type: array, minItems: 20, maxItems: 20, items: { type: number, minimum: -200, maximum: 60 } }
                    profile_m: { type: [array, 'null'], items: { type: number, minimum: -0.01, maximum: 0.01 } }
        contact: { type: string, enum: [linear, hertz] }
        contact_stiffness_n_per_m: { type: number, minimum: 10000000, maximum: 100000000000 }
        wear:
          type: object
          additionalProperties: false
          properties:
            coefficient: { type: number, minimum: 0, maximum: 0.000001, description: 'Wear coefficient K, kg/(N m).' }
            creepage: { type: number, minimum: 0, maximum: 0.1 }
            friction: { type: number, minimum: 0.01, maximum: 1 }
            contact_width_m: { type: number, minimum: 0.001, maximum: 0.05 }
            rail_density_kg_m3: { type: number, exclusiveMinimum: 0 }
            youngs_modulus_pa: { type: number, exclusiveMinimum: 0 }
            poisson: { type: number, minimum: 0, maximum: 0.49 }
            quadrature_step_m: { type: number, minimum: 0.000001, maximum: 0.001 }
            tangential:
              type: string
              enum: [quasi_steady, non_steady, kalker3d, linear_3d]
              default: linear_3d
              description: 'Tangential contact model: the 3D non-steady contact as a linear filter of the load history (linear_3d, the default since 2026-12-24, docs/model.md §7.7: the 3D march''s steady wear and its linear response to load fluctuations, at the cost of a pass), Carter''s quasi-steady solution at the instantaneous force (quasi_steady, the default before), the paper''s non-steady 2D model (non_steady, §7.5), or Kalker''s exact 3D non-steady theory on the model''s patch (kalker3d, §7.6; slow: the ground truth).'
            non_steady_element_m:
              description: 'Element along the rail of the non-steady models, m (default 0.25 mm, with 8 shifted grids): 0.5 mm divided by a whole number from 1 to 16 (each within a ratio of 1e-6; the cost grows as 1/h² to 1/h³).'
              oneOf:
                - { type: number, minimum: 0.0004999995000005001, maximum: 0.0005 }
                - { type: number, minimum: 0.00024999975000025005, maximum: 0.00025000025 }
                - { type: number, minimum: 0.00016666650000016667, maximum: 0.00016666683333333332 }
                - { type: number, minimum: 0.00012499987500012502, maximum: 0.000125000125 }
                - { type: number, minimum: 9.999990000010002e-05, maximum: 0.0001000001 }
                - { type: number, minimum: 8.333325000008333e-05, maximum: 8.333341666666666e-05 }
                - { type: number, minimum: 7.142850000007144e-05, maximum: 7.142864285714285e-05 }
                - { type: number, minimum: 6.249993750006251e-05, maximum: 6.25000625e-05 }
                - { type: number, minimum: 5.5555500000055566e-05, maximum: 5.555561111111111e-05 }
                - { type: number, minimum: 4.999995000005001e-05, maximum: 5.000005e-05 }
                - { type: number, minimum: 4.5454500000045465e-05, maximum: 4.545459090909091e-05 }
                - { type: number, minimum: 4.166662500004167e-05, maximum: 4.166670833333333e-05 }
                - { type: number, minimum: 3.8461500000038466e-05, maximum: 3.846157692307692e-05 }
                - { type: number, minimum: 3.571425000003572e-05, maximum: 3.5714321428571426e-05 }
                - { type: number, minimum: 3.333330000003334e-05, maximum: 3.333336666666667e-05 }
                - { type: number, minimum: 3.1249968750031256e-05, maximum: 3.125003125e-05 }
            non_steady_offsets: { type: integer, minimum: 1, maximum: 128, description: 'Strip grids of the 2D non-steady model, each shifted by a fraction of an element, whose wear is averaged (default 8; docs/model.md §7.6: 8 grids of 0.25 mm converge a freight passage, within 1 % of the peak band of 0.125 mm).' }
            lateral_elements: { type: integer, minimum: 2, maximum: 64, description: 'Elements across the contact width of the 3D model (default 8).' }
            width_pressure: { type: string, enum: [uniform, elliptic], description: 'Pressure across the width of the 3D model''s patch (default elliptic).' }
            staggered_rows: { type: boolean, description: 'Rows of the 3D model staggered along the rail (default true; docs/model.md §7.6).' }
            reference_length_m:
              type: [number, 'null']
              minimum: 0.005
              maximum: 1
              description: 'Reference length of the non-steady model''s 2D elastic kernel, m; null or absent: the width-averaged 3D strip value (9.0 mm for an 8 mm contact width).'
        wear_calibration:
          type: [object, 'null']
          description: A stored calibration (`/v1/calibrations/{id}`) whose fitted K the job uses (null or absent, none); the service sets `wear.coefficient` and `coefficient_kg_per_n_m` at submission. An unknown id is a 422 naming `wear_calibration.id`.
          additionalProperties: false
          required: [id]
          properties:
            id: { type: string }
            coefficient_kg_per_n_m: { type: [number, 'null'] }
        step_m:
          description: 'Distance per time step, m: 0.5 mm divided by a whole number (0.5, 0.25, 0.1667, 0.125 or 0.1 mm; each within a ratio of 1e-6).'
          oneOf:
            - { type: number, minimum: 0.0004999995000005001, maximum: 0.0005000005000004999 }
            - { type: number, minimum: 0.0002499998750000625, maximum: 0.0002500001250000625 }
            - { type: number, minimum: 0.00016666661111112966, maximum: 0.00016666672222224072 }
            - { type: number, minimum: 0.00012499996875000783, maximum: 0.0001250000312500078 }
            - { type: number, minimum: 0.0001, maximum: 0.00010000002000000399 }
        window:
          type: object
          additionalProperties: false
          description: |
            The wear and result window, m along the rail: `start_m` at least 4.8 (3 m end
            clearance and a 1.8 m lead-in) and `end_m` at least `start_m` + 0.5, both short of
            the rail's end by 3 m, the overrun and the longest wheel spacing (with the default
            50 bays of 0.6 m, about 24.5 m); `taper_m` at most a quarter of the window.
          properties:
            start_m: { type: number, minimum: 4.8 }
            end_m: { type: number, minimum: 5.3 }
            taper_m: { type: number, minimum: 0 }
        modal:
          type: object
          additionalProperties: false
          properties:
            cutoff_hz: { type: number, minimum: 500, maximum: 20000 }
            reduction_cutoff_hz: { type: number, minimum: 500, maximum: 40000, description: 'At least `cutoff_hz`.' }
            residual_correction: { type: boolean }
        keep_profiles:
          description: |
            Which iterations keep the rail profile over the result window in the store:
            `all` (default for jobs), `last` (default for study runs) or `{"every": n}` (every
            n-th and the last). Spectra, growth rates and forces are kept for every iteration.
          oneOf:
            - { type: string, enum: [all, last] }
            - type: object
              additionalProperties: false
              required: [every]
              properties: { every: { type: integer, minimum: 1 } }
    Progress:
      type: object
      required: [iteration, iterations, cumulative_passes, total_passes, fraction]
      properties:
        iteration: { type: integer, minimum: 0, description: Last stored iteration. }
        iterations: { type: integer, minimum: 1 }
        cumulative_passes: { type: number, description: Wheel passages represented by the stored iterations. }
        total_passes: { type: number }
        fraction: { type: number, minimum: 0, maximum: 1 }
    Job:
      type: object
      required: [id, name, status, progress, attempts, max_attempts, cancel_requested, error,
                 created_at, updated_at, started_at, finished_at, study_id, links]
      properties:
        id: { type: string }
        name: { type: string }
        status: { $ref: '#/components/schemas/JobStatus' }
        progress: { $ref: '#/components/schemas/Progress' }
        attempts: { type: integer, minimum: 0, description: Claims by a worker so far. }
        max_attempts: { type: integer, minimum: 1 }
        cancel_requested: { type: boolean }
        error: { type: [string, 'null'] }
        created_at: { type: string, format: date-time }
        updated_at: { type: string, format: date-time }
        started_at: { type: [string, 'null'], format: date-time }
        finished_at: { type: [string, 'null'], format: date-time }
        study_id:
          type: [string, 'null']
          format: uuid
          description: |
            The study this job is a run of; `null` for a job submitted alone. A study's job is
            cancelled and deleted with its study (`DELETE /v1/jobs/{id}` is a 409).
        links:
          type: object
          required: [self, iterations, events, spectra, profile]
          properties:
            self: { type: string }
            iterations: { type: string }
            events: { type: string }
            spectra: { type: string }
            profile: { type: string }
            study: { type: string, description: "The study's URL (runs of a study only)." }
        spec:
          type: object
          description: The normalised spec (defaults filled in); in single-job responses only.
    JobPage:
      type: object
      required: [items, next_cursor]
      properties:
        items:
          type: array
          items: { $ref: '#/components/schemas/Job' }
        next_cursor: { type: [string, 'null'] }
    BandLevels:
      type: array
      description: 20 one-third-octave bands, 0.25 m to 0.00315 m (null where non-finite).
      minItems: 20
      maxItems: 20
      items: { type: [number, 'null'] }
    IterationSummary:
      type: object
      required: [iteration, cumulative_passes, mean_depth_m, rms_fluctuation_m,
                 max_fluctuation_m, contact_lost, roughness_level_db, stored_at]
      properties:
        iteration: { type: integer, minimum: 1 }
        cumulative_passes: { type: number }
        mean_depth_m: { type: [number, 'null'], description: Uniform wear depth of this iteration, m. }
        rms_fluctuation_m: { type: [number, 'null'], description: Rms of the applied fluctuating wear, m. }
        max_fluctuation_m: { type: [number, 'null'], description: Largest applied fluctuating wear, m. }
        contact_lost: { type: boolean }
        roughness_level_db: { $ref: '#/components/schemas/BandLevels' }
        stored_at: { type: string, format: date-time }
    IterationPage:
      type: object
      required: [job_id, items, next_cursor]
      properties:
        job_id: { type: string }
        items:
          type: array
          items: { $ref: '#/components/schemas/IterationSummary' }
        next_cursor: { type: [string, 'null'] }
    IterationResult:
      type: object
      required: [iteration, cumulative_passes, roughness_level_db, growth_rate_per_pass, trains, wear]
      properties:
        iteration: { type: integer, minimum: 1 }
        cumulative_passes: { type: number }
        roughness_level_db: { $ref: '#/components/schemas/BandLevels' }
        growth_rate_per_pass: { $ref: '#/components/schemas/BandLevels' }
        trains:
          type: array
          items:
            type: object
            required: [train, share, force_level_db, max_force_n, min_force_n, contact_lost, mean_wear_per_pass_m]
            properties:
              train: { type: string }
              share: { type: number }
              force_level_db:
                type: object
                required: [leading, trailing]
                properties:
                  leading: { $ref: '#/components/schemas/BandLevels' }
                  trailing: { $ref: '#/components/schemas/BandLevels' }
              max_force_n: { type: [number, 'null'] }
              min_force_n: { type: [number, 'null'] }
              contact_lost: { type: boolean }
              mean_wear_per_pass_m: { type: [number, 'null'] }
        wear:
          type: object
          required: [mean_depth_m, rms_fluctuation_m, max_fluctuation_m]
          properties:
            mean_depth_m: { type: [number, 'null'] }
            rms_fluctuation_m: { type: [number, 'null'] }
            max_fluctuation_m: { type: [number, 'null'] }
    SpectraMatrix:
      type: object
      required: [job_id, quantity, unit, wavelength_m, iterations, cumulative_passes, series]
      properties:
        job_id: { type: string }
        quantity: { type: string, enum: [roughness, growth, force] }
        unit: { type: string }
        train: { type: string, description: The one series' train (force, one series). }
        wheel: { type: string, enum: [leading, trailing], description: The one series' wheel (force, one series). }
        wavelength_m:
          type: array
          description: Row labels, band centre wavelengths, m.
          items: { type: number }
        iterations:
          type: array
          description: Column labels.
          items: { type: integer }
        cumulative_passes:
          type: array
          items: { type: number }
        values:
          description: The one series' values[band][column] (null where non-finite), when the answer has one series.
          $ref: '#/components/schemas/BandMatrix'
        series:
          type: array
          minItems: 1
          items:
            type: object
            required: [values]
            additionalProperties: false
            properties:
              train: { type: string }
              wheel: { type: string, enum: [leading, trailing] }
              values: { $ref: '#/components/schemas/BandMatrix' }
        initial_db:
          type: array
          description: Roughness only. The job's initial roughness per band (iteration 0), dB re 1 µm.
          minItems: 20
          maxItems: 20
          items: { type: [number, 'null'] }
        limit_db:
          type: array
          description: Roughness only. The ISO 3095:2013 limit per band, dB re 1 µm.
          minItems: 20
          maxItems: 20
          items: { type: number }
    BandMatrix:
      type: array
      description: values[band][column] (null where non-finite).
      items:
        type: array
        items: { type: [number, 'null'] }
    Profile:
      type: object
      required: [job_id, iteration, x0_m, dx_m, decimate, heights_m]
      properties:
        job_id: { type: string }
        iteration: { type: integer, minimum: 1 }
        x0_m: { type: number, description: Position of the first sample, m. }
        dx_m: { type: number, description: Spacing of the returned samples, m. }
        decimate: { type: integer, minimum: 1 }
        heights_m:
          type: array
          items: { type: [number, 'null'] }
    Curve:
      type: object
      required: [x_m, magnitude_m_per_n, phase_rad]
      properties:
        x_m: { type: number }
        magnitude_m_per_n: { type: array, items: { type: [number, 'null'] } }
        phase_rad: { type: array, items: { type: [number, 'null'] } }
    TrackReceptance:
      type: object
      required: [method, frequency_hz, above_sleeper, mid_span, pinned_pinned_hz,
                 pinned_pinned_level_db, modes]
      properties:
        method: { type: string, enum: [direct, modal] }
        frequency_hz: { type: array, items: { type: number } }
        above_sleeper: { $ref: '#/components/schemas/Curve' }
        mid_span: { $ref: '#/components/schemas/Curve' }
        pinned_pinned_hz: { type: [number, 'null'] }
        pinned_pinned_level_db: { type: [number, 'null'] }
        modes: { type: integer, minimum: 0 }
    Receptance:
      type: object
      required: [method, pads, damper, frequency_hz, above_sleeper, mid_span, pinned_pinned_hz,
                 pinned_pinned_level_db, modes, elapsed_s]
      properties:
        method: { type: string, enum: [direct, modal] }
        pads: { type: string }
        damper: { type: string }
        frequency_hz: { type: array, items: { type: number } }
        above_sleeper: { $ref: '#/components/schemas/Curve' }
        mid_span: { $ref: '#/components/schemas/Curve' }
        pinned_pinned_hz: { type: number }
        pinned_pinned_level_db: { type: [number, 'null'] }
        modes: { type: integer, minimum: 0 }
        elapsed_s: { type: number }
    RoughnessLimit:
      type: object
      required: [standard, unit, wavelength_m, level_db]
      properties:
        standard: { type: string }
        unit: { type: string }
        wavelength_m: { type: array, minItems: 20, maxItems: 20, items: { type: number } }
        level_db: { type: array, minItems: 20, maxItems: 20, items: { type: number } }
    CalibrationRequest:
      type: object
      additionalProperties: false
      required: [before, after, between]
      description: '`before` and `after` are two different stored records processed with the same parameters.'
      if:
        properties: { between: { required: [days], properties: { days: { not: { type: 'null' } } } } }
      then:
        required: [spec]
        properties:
          spec:
            required: [traffic]
            properties: { traffic: { items: { required: [trains_per_day], properties: { trains_per_day: { not: { type: 'null' } } } } } }
      properties:
        name: { type: [string, 'null'], maxLength: 200 }
        before: { type: string, description: Id of the earlier stored record. }
        after: { type: string, description: Id of the later stored record (processed with the same parameters). }
        between:
          type: object
          additionalProperties: false
          description: Exactly one of the two.
          oneOf:
            - allOf: [ { required: [wheel_passages], properties: { wheel_passages: { not: { type: 'null' } } } }, { not: { required: [days], properties: { days: { not: { type: 'null' } } } } } ]
            - allOf: [ { required: [days], properties: { days: { not: { type: 'null' } } } }, { not: { required: [wheel_passages], properties: { wheel_passages: { not: { type: 'null' } } } } } ]
          properties:
            wheel_passages: { type: [number, 'null'], minimum: 1, maximum: 100000000, description: 'Wheel passages between the records (one wear step of them: at most the 1e8 passes per iteration of a job spec).' }
            days: { type: [number, 'null'], exclusiveMinimum: 0, maximum: 36500, description: 'Days between the records; the spec''s traffic must give trains_per_day.' }
        mode: { type: [string, 'null'], enum: [profile, spectrum, null], default: profile }
        seeds: { type: [array, 'null'], minItems: 1, maxItems: 10, items: { type: integer, minimum: 0, maximum: 18446744073709551615 } }
        spec: { $ref: '#/components/schemas/JobSpec' }
    Calibration:
      type: object
      required: [id, name, created_at, before, after, mode, between, coefficient_kg_per_n_m,
                 interval_95_kg_per_n_m, reference_coefficient_kg_per_n_m, wheel_passages, seeds,
                 r_squared, rms_residual_db, max_predicted_growth_db, at_search_bound, bands,
                 per_train, links]
      properties:
        id: { type: string }
        name: { type: string }
        created_at: { type: string, format: date-time }
        before: { type: string }
        after: { type: string }
        mode: { type: string, enum: [profile, spectrum] }
        between: { type: object }
        coefficient_kg_per_n_m: { type: number, description: 'The fitted wear coefficient K, kg/(N m).' }
        interval_95_kg_per_n_m: { type: array, minItems: 2, maxItems: 2, items: { type: number }, description: 95 % regression interval of K (band-to-band consistency of the fit). }
        reference_coefficient_kg_per_n_m: { type: number }
        wheel_passages: { type: number }
        seeds: { type: array, items: { type: integer } }
        r_squared: { type: [number, 'null'], description: Share of the measured growth's variance over the bands that the fit explains. }
        rms_residual_db: { type: number }
        max_predicted_growth_db: { type: number, description: 'Largest predicted band growth, dB: the one-step fit holds while this is a few dB.' }
        at_search_bound: { type: boolean }
        bands:
          type: array
          items:
            type: object
            required: [wavelength_m, measured_growth_db, predicted_growth_db, residual_db]
            properties:
              wavelength_m: { type: number }
              measured_growth_db: { type: number }
              predicted_growth_db: { type: number }
              residual_db: { type: number }
        per_train: { type: string, description: Why K is not given per train type. }
        links:
          type: object
          required: [self, chart]
          properties:
            self: { type: string }
            chart: { type: string }
    RoughnessRecord:
      type: object
      required: [id, name, created_at, samples, dx_m, length_m, max_exceedance_db, links]
      properties:
        id: { type: string }
        name: { type: string }
        created_at: { type: string }
        samples: { type: integer, minimum: 3 }
        dx_m: { type: number }
        length_m: { type: number }
        max_exceedance_db:
          type: [number, 'null']
          description: Largest band level minus the ISO 3095 limit over the estimated bands, dB.
        links:
          type: object
          required: [self, csv, chart]
          properties:
            self: { type: string }
            csv: { type: string }
            chart: { type: string }
        report: { $ref: '#/components/schemas/RoughnessReport' }
    RoughnessReport:
      type: object
      description: What the processing did and its spectrum.
      required: [params, record, spikes, processed_length_m, spectrum, iso3095_limit_db, exceedance_db, max_exceedance_db]
      properties:
        params:
          type: object
          description: Every step's parameters (spikes, pre_filter, curvature, spectrum).
          required: [spikes, pre_filter, curvature, spectrum]
        record:
          type: object
          required: [x0_m, dx_m, samples, length_m, rms_m]
        spikes:
          type: object
          required: [samples_replaced, runs]
        processed_length_m: { type: number }
        spectrum:
          type: object
          required: [wavelength_m, level_db, segments, segment_m]
          properties:
            wavelength_m: { type: array, minItems: 20, maxItems: 20, items: { type: number } }
            level_db:
              type: array
              minItems: 20
              maxItems: 20
              items: { type: [number, 'null'] }
              description: dB re 1 µm; null for a band not estimated.
            segments: { type: integer, minimum: 1 }
            segment_m: { type: number }
        iso3095_limit_db: { type: array, minItems: 20, maxItems: 20, items: { type: number } }
        exceedance_db: { type: array, minItems: 20, maxItems: 20, items: { type: [number, 'null'] } }
        max_exceedance_db: { type: [number, 'null'] }
    RoughnessRecordPage:
      type: object
      required: [items, next_cursor]
      properties:
        items: { type: array, items: { $ref: '#/components/schemas/RoughnessRecord' } }
        next_cursor: { type: [string, 'null'] }
    Health:
      type: object
      required: [status]
      properties:
        status: { type: string }
        workers: { type: integer }
