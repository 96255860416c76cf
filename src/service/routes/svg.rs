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
