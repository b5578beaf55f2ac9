//! `serve`: `dist/` on 127.0.0.1, with the encodings, types and cache headers a host should
//! send.

use crate::web::is_hashed;
use std::path::Path;

use crate::web::build_web;
use crate::{root, Result};

pub fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("css") => "text/css; charset=utf-8",
        Some("png") => "image/png",
        Some("svg") => "image/svg+xml",
        Some("webmanifest") => "application/manifest+json",
        _ => "application/octet-stream",
    }
}

pub fn serve(port: u16) -> Result {
    build_web(true)?;
    let dist = root().join("dist");
    let (server, port) = (port..port.saturating_add(20))
        .find_map(|p| {
            tiny_http::Server::http(("127.0.0.1", p))
                .ok()
                .map(|s| (s, p))
        })
        .ok_or("no free port")?;
    println!("Lousa is served at http://127.0.0.1:{port}/  (Ctrl-C to stop)");
    println!("Example link: http://127.0.0.1:{port}/#perspective?d=-2&p=1,0.5,-4&step=2");
    for request in server.incoming_requests() {
        let response = respond(&dist, &request);
        let _ = request.respond(response);
    }
    Ok(())
}

pub fn header(name: &str, value: &str) -> Option<tiny_http::Header> {
    tiny_http::Header::from_bytes(name.as_bytes(), value.as_bytes()).ok()
}

/// What the server sends for a request: the file in the compressed form the browser accepts
/// (brotli, then gzip), its type, and how long it may be cached (for ever for files named by
/// their content, revalidated every time for the page, the worker and the rest).
pub fn respond(
    dist: &Path,
    request: &tiny_http::Request,
) -> tiny_http::Response<std::io::Cursor<Vec<u8>>> {
    let url = request
        .url()
        .split(['?', '#'])
        .next()
        .unwrap_or("/")
        .to_owned();
    let relative = url.trim_start_matches('/');
    let relative = if relative.is_empty() || relative.ends_with('/') {
        format!("{relative}index.html")
    } else {
        relative.to_owned()
    };
    let path = dist.join(&relative);
    let inside = path
        .canonicalize()
        .ok()
        .zip(dist.canonicalize().ok())
        .is_some_and(|(p, d)| p.starts_with(d));
    if !inside || !path.is_file() {
        return tiny_http::Response::from_string("not found").with_status_code(404);
    }
    let accepts = request
        .headers()
        .iter()
        .find(|h| h.field.equiv("Accept-Encoding"))
        .map(|h| h.value.as_str().to_owned())
        .unwrap_or_default();
    let encodings = [("br", ".br"), ("gzip", ".gz")];
    let chosen = encodings.iter().find(|(name, suffix)| {
        accepts
            .split(',')
            .any(|a| a.trim().split(';').next() == Some(name))
            && Path::new(&format!("{}{suffix}", path.display())).is_file()
    });
    let (bytes, encoding) = match chosen {
        Some((name, suffix)) => (
            std::fs::read(format!("{}{suffix}", path.display())).ok(),
            Some(*name),
        ),
        None => (std::fs::read(&path).ok(), None),
    };
    let Some(bytes) = bytes else {
        return tiny_http::Response::from_string("not found").with_status_code(404);
    };
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    let cache = if is_hashed(name) {
        "public, max-age=31536000, immutable"
    } else {
        "no-cache"
    };
    let mut response = tiny_http::Response::from_data(bytes);
    for h in [
        header("Content-Type", content_type(&path)),
        header("Cache-Control", cache),
        header("Vary", "Accept-Encoding"),
        encoding.and_then(|e| header("Content-Encoding", e)),
    ]
    .into_iter()
    .flatten()
    {
        response.add_header(h);
    }
    response
}
