// Lousa's service worker: the app keeps working offline, and a new build is never hidden
// behind an old one (the trap of a fixed cache name with cache-first for everything).
//
// - The cache's name carries the build's hash; `cargo xtask build-web` writes it and the
//   list of the build's files below (this file is a template; dist/sw.js is the real one).
// - The page itself (index.html, navigations) is fetched from the network first, the cache
//   only answering when offline: a redeploy is seen at the next load.
// - Every other file of the build has its content hash in its name, so it can be served
//   from the cache for ever: a new build asks for new names.
// - Caches of older builds are deleted when this worker activates; sw.js itself is never
//   cached (the server sends it with no-cache, and it is not in the list).

const BUILD = "__LOUSA_BUILD__";
const FILES = __LOUSA_FILES__;
const CACHE = `lousa-${BUILD}`;

self.addEventListener("install", (event) => {
  event.waitUntil(
    caches
      .open(CACHE)
      .then((cache) => cache.addAll(["./", ...FILES]))
      .then(() => self.skipWaiting()),
  );
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((names) => Promise.all(names.filter((n) => n.startsWith("lousa-") && n !== CACHE).map((n) => caches.delete(n))))
      .then(() => self.clients.claim()),
  );
});

function isPage(request) {
  if (request.mode === "navigate") return true;
  const path = new URL(request.url).pathname;
  return path.endsWith("/") || path.endsWith("/index.html");
}

self.addEventListener("fetch", (event) => {
  const request = event.request;
  if (request.method !== "GET" || new URL(request.url).origin !== self.location.origin) return;
  if (new URL(request.url).pathname.endsWith("/sw.js")) return;
  if (isPage(request)) {
    // Network first: a new build shows at the next load; the cache only when offline.
    event.respondWith(
      fetch(request)
        .then((response) => {
          if (response.ok) {
            const copy = response.clone();
            caches.open(CACHE).then((cache) => cache.put("./", copy));
          }
          return response;
        })
        .catch(() => caches.open(CACHE).then((cache) => cache.match("./")).then((hit) => hit ?? Response.error())),
    );
    return;
  }
  // The build's files: named by their content, so the cache is always right.
  event.respondWith(
    caches.open(CACHE).then((cache) =>
      cache.match(request).then(
        (hit) =>
          hit ??
          fetch(request).then((response) => {
            if (response.ok) cache.put(request, response.clone());
            return response;
          }),
      ),
    ),
  );
});
