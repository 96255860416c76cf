//! The one SVG answer of the chart routes.

/// An SVG chart as the answer (`image/svg+xml`).
pub fn svg(body: String) -> axum::response::Response {
    use axum::response::IntoResponse;
    (
        [(
            axum::http::header::CONTENT_TYPE,
            axum::http::HeaderValue::from_static("image/svg+xml"),
        )],
        body,
    )
        .into_response()
}

/// A chart over the one-third-octave wavelength bands (a record's spectrum, a calibration's
/// growth), drawn 640 × 420 px, as the answer; `what` names it in an error.
pub fn band_chart(
    fig: &crate::chart::Figure,
    what: &str,
) -> Result<axum::response::Response, crate::service::error::ApiError> {
    let body = crate::chart::render_svg(fig, &crate::physics::bands::nominal_centres_m(), 640, 420)
        .map_err(|e| crate::service::error::ApiError::Internal(format!("chart of {what}: {e}")))?;
    Ok(svg(body))
}
