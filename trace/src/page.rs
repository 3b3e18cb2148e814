//! The page a live run serves to a browser: the static files of `web/` (embedded, so an
//! installed binary serves them too) over plain HTTP on a port of its own, beside the
//! WebSocket server. The page is one more client of that server's protocol, like Foxglove: it
//! watches the same channels and steers through the same services and parameters, so nothing
//! here knows about the run.
//!
//! Only `GET` and `HEAD` of the few files below are answered; nothing is read from disk.

use std::io::{Read, Write};
use std::net::{Shutdown, SocketAddr, TcpListener, TcpStream};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::thread::JoinHandle;
use std::time::Duration;

/// The page's files: (path, content type, content).
const FILES: &[(&str, &str, &str)] = &[
    (
        "/",
        "text/html; charset=utf-8",
        include_str!("../../web/index.html"),
    ),
    (
        "/app.js",
        "text/javascript; charset=utf-8",
        include_str!("../../web/app.js"),
    ),
    (
        "/protocol.js",
        "text/javascript; charset=utf-8",
        include_str!("../../web/protocol.js"),
    ),
    (
        "/style.css",
        "text/css; charset=utf-8",
        include_str!("../../web/style.css"),
    ),
];

/// The largest request head read (bytes): a browser's GET fits many times over.
const MAX_HEAD: usize = 16 * 1024;
/// Connections served at once at most; more are closed at once.
const MAX_CONNECTIONS: usize = 32;

/// A running page server.
#[derive(Debug)]
pub struct PageServer {
    addr: SocketAddr,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl PageServer {
    /// Serves the page on `addr` (port 0: any free port), pointing it at the WebSocket server
    /// on port `ws_port` of the host the page was loaded from.
    pub fn start(addr: SocketAddr, ws_port: u16) -> std::io::Result<Self> {
        let listener = TcpListener::bind(addr)?;
        let addr = listener.local_addr()?;
        let stop = Arc::new(AtomicBool::new(false));
        let config: Arc<str> = format!("{{\"ws_port\": {ws_port}}}").into();
        let thread = {
            let stop = stop.clone();
            std::thread::Builder::new()
                .name("isoswarm-page".into())
                .spawn(move || accept(listener, &stop, &config))?
        };
        Ok(Self {
            addr,
            stop,
            thread: Some(thread),
        })
    }

    /// The address bound.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// The page's URL.
    pub fn url(&self) -> String {
        format!("http://{}/", self.addr)
    }
}

impl Drop for PageServer {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        // Wakes the blocking accept; an unspecified address is reached through loopback.
        let mut wake = self.addr;
        if wake.ip().is_unspecified() {
            wake.set_ip(match wake {
                SocketAddr::V4(_) => std::net::Ipv4Addr::LOCALHOST.into(),
                SocketAddr::V6(_) => std::net::Ipv6Addr::LOCALHOST.into(),
            });
        }
        let _ = TcpStream::connect_timeout(&wake, Duration::from_millis(200));
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

fn accept(listener: TcpListener, stop: &AtomicBool, config: &Arc<str>) {
    let busy = Arc::new(AtomicUsize::new(0));
    for conn in listener.incoming() {
        if stop.load(Ordering::Relaxed) {
            return;
        }
        let Ok(stream) = conn else { continue };
        if busy.fetch_add(1, Ordering::SeqCst) >= MAX_CONNECTIONS {
            busy.fetch_sub(1, Ordering::SeqCst);
            let _ = stream.shutdown(Shutdown::Both);
            continue;
        }
        let (mine, config) = (busy.clone(), config.clone());
        let spawned = std::thread::Builder::new()
            .name("isoswarm-page-conn".into())
            .spawn(move || {
                let _ = serve(stream, &config);
                mine.fetch_sub(1, Ordering::SeqCst);
            });
        if spawned.is_err() {
            // The place was taken for a thread that never ran.
            busy.fetch_sub(1, Ordering::SeqCst);
        }
    }
}

/// Answers one request on `stream`.
fn serve(mut stream: TcpStream, config: &str) -> std::io::Result<()> {
    stream.set_read_timeout(Some(Duration::from_secs(5)))?;
    stream.set_write_timeout(Some(Duration::from_secs(5)))?;
    let mut head = Vec::with_capacity(1024);
    let mut chunk = [0u8; 1024];
    while !head.windows(4).any(|w| w == b"\r\n\r\n") {
        if head.len() > MAX_HEAD {
            return respond(
                &mut stream,
                431,
                "text/plain",
                b"request head too large",
                true,
            );
        }
        let n = stream.read(&mut chunk)?;
        if n == 0 {
            return Ok(());
        }
        head.extend_from_slice(&chunk[..n]);
    }
    let line = head.split(|&b| b == b'\r').next().unwrap_or_default();
    let line = String::from_utf8_lossy(line);
    let mut parts = line.split(' ');
    let (method, target) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
    let with_body = match method {
        "GET" => true,
        "HEAD" => false,
        _ => return respond(&mut stream, 405, "text/plain", b"only GET and HEAD", true),
    };
    let path = target.split(['?', '#']).next().unwrap_or("");
    let path = if path == "/index.html" { "/" } else { path };
    if path == "/config.json" {
        return respond(
            &mut stream,
            200,
            "application/json",
            config.as_bytes(),
            with_body,
        );
    }
    match FILES.iter().find(|(p, _, _)| *p == path) {
        Some((_, kind, body)) => respond(&mut stream, 200, kind, body.as_bytes(), with_body),
        None => respond(&mut stream, 404, "text/plain", b"not found", with_body),
    }
}

fn respond(
    stream: &mut TcpStream,
    code: u16,
    kind: &str,
    body: &[u8],
    with_body: bool,
) -> std::io::Result<()> {
    let reason = match code {
        200 => "OK",
        404 => "Not Found",
        405 => "Method Not Allowed",
        _ => "Request Header Fields Too Large",
    };
    let head = format!(
        "HTTP/1.1 {code} {reason}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\n\
         Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n\
         Content-Security-Policy: default-src 'self'; connect-src 'self' ws: wss:; \
         img-src 'self' data:\r\nConnection: close\r\n\r\n",
        body.len()
    );
    stream.write_all(head.as_bytes())?;
    if with_body {
        stream.write_all(body)?;
    }
    stream.flush()?;
    let _ = stream.shutdown(Shutdown::Write);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn get(addr: SocketAddr, request: &str) -> String {
        let mut s = TcpStream::connect(addr).unwrap();
        s.write_all(request.as_bytes()).unwrap();
        let mut out = String::new();
        s.read_to_string(&mut out).unwrap();
        out
    }

    #[test]
    fn the_page_and_its_files_are_served_and_nothing_else() {
        let p = PageServer::start("127.0.0.1:0".parse().unwrap(), 4321).unwrap();
        let index = get(p.addr(), "GET / HTTP/1.1\r\nHost: x\r\n\r\n");
        assert!(index.starts_with("HTTP/1.1 200 OK"), "{index}");
        assert!(index.contains("<canvas"));
        for f in ["/app.js", "/protocol.js", "/style.css", "/index.html?x=1"] {
            let r = get(p.addr(), &format!("GET {f} HTTP/1.1\r\n\r\n"));
            assert!(r.starts_with("HTTP/1.1 200 OK"), "{f}: {r}");
        }
        let config = get(p.addr(), "GET /config.json HTTP/1.1\r\n\r\n");
        assert!(config.ends_with("{\"ws_port\": 4321}"), "{config}");
        for bad in ["/../Cargo.toml", "/etc/passwd", "/web/app.js"] {
            let r = get(p.addr(), &format!("GET {bad} HTTP/1.1\r\n\r\n"));
            assert!(r.starts_with("HTTP/1.1 404"), "{bad}: {r}");
        }
        let post = get(p.addr(), "POST / HTTP/1.1\r\n\r\n");
        assert!(post.starts_with("HTTP/1.1 405"));
        let head = get(p.addr(), "HEAD / HTTP/1.1\r\n\r\n");
        assert!(head.ends_with("\r\n\r\n"), "HEAD has no body");
        let huge = format!("GET / HTTP/1.1\r\nX: {}", "a".repeat(40_000));
        let mut s = TcpStream::connect(p.addr()).unwrap();
        let _ = s.write_all(huge.as_bytes());
        let mut out = String::new();
        let _ = s.read_to_string(&mut out);
        assert!(out.starts_with("HTTP/1.1 431"), "{out}");
    }
}
