// Lousa in a real browser: Debian's headless Chromium, WebGL2 through SwiftShader.
//
//   node tests/browser/run.mjs <dist dir> [--measure]
//
// Serves the built page from <dist dir> on 127.0.0.1 (nothing else is reachable), then
// checks what a student and a teacher would meet: deep links draw, different links draw
// different pictures, dragging updates the link, bad links do not break anything, and the
// page explains itself when the app panics, when the GPU context is lost, and when the
// browser has no WebGL2. With --measure it reports the time to the first drawn frame.
// LOUSA_SHOTS=<dir> keeps every screenshot the checks look at (for debugging a failure).

import { chromium } from "playwright-core";
import { codePageTests } from "./code_page.mjs";
import { PNG } from "pngjs";
import http from "node:http";
import fs from "node:fs";
import path from "node:path";
import os from "node:os";

const distDir = path.resolve(process.argv[2] ?? "dist");
const measureOnly = process.argv.includes("--measure");
const executablePath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const chromiumArgs = [
  "--no-sandbox",
  "--enable-unsafe-swiftshader",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

// Colours of the perspective lesson (src/lessons/perspective/mod.rs), as sRGB bytes.
const IMAGE_COLOR = [242, 77, 217]; // p', the projected point
const POINT_COLOR = [255, 153, 26]; // p

const DEFAULT_LINK = "#perspective?d=-2&p=1,0.5,-4&step=2";
const OTHER_LINK = "#perspective?d=-4&p=-2,1.5,-6&step=2&yaw=-30&pitch=35";

// ---------------------------------------------------------------------------------------
// A static server for dist/ (correct MIME types matter for WebAssembly streaming).

const types = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".wasm": "application/wasm",
  ".css": "text/css; charset=utf-8",
  ".webmanifest": "application/manifest+json",
  ".png": "image/png",
  ".svg": "image/svg+xml",
};
const requestedPaths = [];

function startServer(root = distDir) {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, "http://x");
    requestedPaths.push(url.pathname);
    const file = path.join(root, url.pathname.endsWith("/") ? url.pathname + "index.html" : decodeURIComponent(url.pathname));
    if (!file.startsWith(root) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      res.writeHead(404).end("not found");
      return;
    }
    // As `cargo xtask serve` does: the page and the worker are revalidated every time.
    const hashed = /\.[0-9a-f]{12}\./.test(path.basename(file));
    res.writeHead(200, {
      "Content-Type": types[path.extname(file)] ?? "application/octet-stream",
      "Cache-Control": hashed ? "public, max-age=31536000, immutable" : "no-cache",
    });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve(server)));
}

// ---------------------------------------------------------------------------------------
// Pixels

function decode(buffer) {
  return PNG.sync.read(buffer);
}

function near(data, i, [r, g, b], tolerance = 14) {
  return Math.abs(data[i] - r) <= tolerance && Math.abs(data[i + 1] - g) <= tolerance && Math.abs(data[i + 2] - b) <= tolerance;
}

/** Pixels of a colour (optionally inside a region), with their centroid. */
function findColor(png, color, region = null) {
  let count = 0;
  let sx = 0;
  let sy = 0;
  const { width, height, data } = png;
  const [x0, y0, x1, y1] = region ?? [0, 0, width, height];
  for (let y = Math.max(0, y0); y < Math.min(height, y1); y++) {
    for (let x = Math.max(0, x0); x < Math.min(width, x1); x++) {
      if (near(data, (y * width + x) * 4, color)) {
        count++;
        sx += x;
        sy += y;
      }
    }
  }
  return { count, x: count ? sx / count : NaN, y: count ? sy / count : NaN };
}

/** The centre of the densest patch of a colour: a round marker, not a label of that colour. */
function findMarker(png, color, region) {
  const { width, data } = png;
  const [x0, y0, x1, y1] = region;
  const hits = [];
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      if (near(data, (y * width + x) * 4, color)) hits.push([x, y]);
    }
  }
  let best = null;
  for (const [x, y] of hits) {
    let n = 0;
    for (const [u, v] of hits) if (Math.abs(u - x) <= 5 && Math.abs(v - y) <= 5) n++;
    if (!best || n > best.n) best = { x, y, n };
  }
  return best ?? { x: NaN, y: NaN, n: 0 };
}

function differingFraction(a, b) {
  if (a.width !== b.width || a.height !== b.height) return 1;
  let differing = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]);
    if (d > 30) differing++;
  }
  return differing / (a.width * a.height);
}

// The edges of hard shadows on a grey floor (as in the shadow lesson): pairs of grey pixels
// 3 px apart (across the anti-aliased edge) where every channel of the darker one is at
// `ratio` (± 0.04) of the lighter one — the floor's lighting hardly changes over 3 px, so
// only the shadow's darkening gives that ratio (grid lines darken by 0.55). Returns how many
// and where they are on average.
function shadowEdges(picture, region, ratio) {
  const [x0, y0, x1, y1] = region;
  const d = picture.data;
  const at = (x, y) => (y * picture.width + x) * 4;
  const grey = (i) => d[i] > 100 && Math.abs(d[i] - d[i + 1]) < 14 && Math.abs(d[i + 1] - d[i + 2]) < 18;
  const darkened = (lit, dark) => [0, 1, 2].every((c) => Math.abs(d[dark + c] / d[lit + c] - ratio) < 0.04);
  let n = 0, sx = 0, sy = 0;
  for (let y = y0; y < y1 - 3; y++) {
    for (let x = x0; x < x1 - 3; x++) {
      const i = at(x, y);
      for (const j of [at(x + 3, y), at(x, y + 3)]) {
        const [lit, dark] = d[i] > d[j] ? [i, j] : [j, i];
        if (grey(lit) && darkened(lit, dark)) {
          n++;
          sx += x;
          sy += y;
        }
      }
    }
  }
  return { n, x: n ? sx / n : 0, y: n ? sy / n : 0 };
}

// ---------------------------------------------------------------------------------------
// Harness

const results = [];
async function test(name, body) {
  const started = Date.now();
  try {
    await body();
    results.push({ name, ok: true });
    console.log(`ok    ${name} (${Date.now() - started} ms)`);
  } catch (error) {
    results.push({ name, ok: false });
    console.log(`FAIL  ${name}\n      ${error?.stack ?? error}`);
  }
}

function assert(condition, message) {
  if (!condition) throw new Error(message);
}

/** A page that records console errors and uncaught exceptions. */
async function newPage(context) {
  const page = await context.newPage();
  page.errors = [];
  page.on("console", (msg) => {
    if (msg.type() === "error") page.errors.push(`console.error: ${msg.text()}`);
  });
  page.on("pageerror", (error) => page.errors.push(`page error: ${error.message}`));
  page.on("request", (request) => {
    if (!request.url().startsWith(baseUrl)) page.errors.push(`request left the origin: ${request.url()}`);
  });
  return page;
}

async function openLesson(page, link, pictures = 4) {
  await page.goto(baseUrl + "/" + link);
  await page.waitForFunction(
    (n) => window.lousaProblem || (window.lousaHandle && window.lousaHandle.picturesDrawn() >= n),
    pictures,
    { timeout: 60_000 },
  );
  const problem = await page.evaluate(() => window.lousaProblem ?? null);
  assert(problem === null, `the page reported a problem: ${problem}`);
  // Let egui settle (layout can take a second frame).
  await page.waitForTimeout(600);
}

async function shot(page) {
  const bytes = await page.screenshot();
  if (process.env.LOUSA_SHOTS) fs.writeFileSync(`${process.env.LOUSA_SHOTS}/${Date.now()}.png`, bytes);
  return decode(bytes);
}

async function hash(page) {
  return page.evaluate(() => decodeURIComponent(window.location.hash));
}

// ---------------------------------------------------------------------------------------

const server = await startServer();
const baseUrl = `http://127.0.0.1:${server.address().port}`;
const browser = await chromium.launch({ executablePath, args: chromiumArgs, headless: true });

if (measureOnly) {
  const times = [];
  for (let i = 0; i < 5; i++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    const page = await context.newPage();
    await page.goto(baseUrl + "/" + DEFAULT_LINK);
    await page.waitForFunction(() => window.lousaFirstFrameMs !== undefined, null, { timeout: 60_000 });
    times.push(await page.evaluate(() => window.lousaFirstFrameMs));
    await context.close();
  }
  times.sort((a, b) => a - b);
  console.log(`first drawn frame after navigation: median ${(times[2] / 1000).toFixed(2)} s (runs: ${times.map((t) => (t / 1000).toFixed(2)).join(", ")} s)`);
  await browser.close();
  server.close();
  process.exit(0);
}

const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
const page = await newPage(context);
let first;

await test("a deep link opens the lesson and draws it (pixels of p and p')", async () => {
  await openLesson(page, DEFAULT_LINK);
  first = await shot(page);
  const image = findColor(first, IMAGE_COLOR);
  const point = findColor(first, POINT_COLOR);
  assert(image.count > 150, `too few pixels of p' (${image.count})`);
  assert(point.count > 150, `too few pixels of p (${point.count})`);
  const loadingHidden = await page.evaluate(() => document.getElementById("loading").classList.contains("hidden"));
  assert(loadingHidden, "the loading indicator is still shown");
  const gl = await page.evaluate(() => !!document.createElement("canvas").getContext("webgl2"));
  assert(gl, "WebGL2 is not available in this Chromium (SwiftShader)");
});

await test("another deep link draws a different picture", async () => {
  await openLesson(page, OTHER_LINK);
  const other = await shot(page);
  const fraction = differingFraction(first, other);
  assert(fraction > 0.02, `pictures too similar (${(fraction * 100).toFixed(2)}% of pixels differ)`);
  assert(findColor(other, IMAGE_COLOR).count > 100, "p' is not drawn in the second state");
  const link = await hash(page);
  assert(link.includes("d=-4") && link.includes("p=-2,1.5,-6"), `link not kept: ${link}`);
});

await test("dragging p in the world view changes the link", async () => {
  await openLesson(page, DEFAULT_LINK);
  const before = await hash(page);
  const picture = await shot(page);
  // The world view is the large view at the top left of the content area.
  const region = [215, 40, Math.floor(picture.width * 0.6), 390];
  const p = findMarker(picture, POINT_COLOR, region);
  assert(p.n > 40, `p not found in the world view (${p.n} pixels)`);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(p.x + 6 * i, p.y + 4 * i);
    await page.waitForTimeout(30);
  }
  await page.mouse.up();
  await page.waitForTimeout(400);
  const after = await hash(page);
  assert(after !== before, "the link did not change");
  assert(!after.includes("p=1,0.5,-4"), `p did not move: ${after}`);
  const moved = findMarker(await shot(page), POINT_COLOR, region);
  assert(Math.hypot(moved.x - p.x, moved.y - p.y) > 15, "p did not move on screen");
});

await test("editing the address bar's hash reopens that state", async () => {
  await page.evaluate(() => {
    window.location.hash = "#perspective?d=-3&p=2,1,-5&step=0";
  });
  await page.waitForFunction(() => window.location.hash.includes("yaw="), null, { timeout: 10_000 });
  const link = await hash(page);
  assert(link.includes("d=-3") && link.includes("p=2,1,-5") && link.includes("step=0"), `state not applied: ${link}`);
  // At step 0 the division is not applied yet: no p' anywhere.
  await page.waitForTimeout(400);
  assert(findColor(await shot(page), IMAGE_COLOR).count < 20, "p' is drawn before the division step");
});

await test("malformed and unknown link values fall back without breaking the page", async () => {
  await openLesson(page, "#perspective?d=banana&p=1,2&step=9&zz=1&d=5");
  const link = await hash(page);
  assert(link.includes("d=-2") && link.includes("p=1,0.5,-4") && link.includes("step=2"), `defaults not used: ${link}`);
  assert(!(await page.evaluate(() => window.lousaHandle.hasPanicked())), "the app panicked");
  await openLesson(page, "#no-such-lesson?x=1");
  assert((await hash(page)).startsWith("#perspective?"), "unknown lesson did not fall back to the first");
  await openLesson(page, "#perspective?" + "%ZZ&&==,,;".repeat(50));
  assert(!(await page.evaluate(() => window.lousaHandle.hasPanicked())), "garbage made the app panic");
});

await test("nothing repaints while nothing moves", async () => {
  await openLesson(page, DEFAULT_LINK);
  await page.mouse.move(5, 795);
  await page.waitForTimeout(1000);
  const before = await page.evaluate(() => window.lousaHandle.picturesDrawn());
  await page.waitForTimeout(2500);
  const after = await page.evaluate(() => window.lousaHandle.picturesDrawn());
  assert(after === before, `${after - before} pictures drawn while idle`);
});

await test("the shadow lesson opens by deep link, and moving the light moves the shadow", async () => {
  const region = [215, 40, Math.floor(1280 * 0.6), 420];
  await openLesson(page, "#shadow?light=1.5,5,1&n=1", 3);
  const a = await shot(page);
  const qa = findMarker(a, IMAGE_COLOR, region);
  assert(qa.n > 30, `the shadow point q is not drawn (${qa.n})`);
  await openLesson(page, "#shadow?light=-3,2.5,-1&n=1", 3);
  const b = await shot(page);
  // Both pictures have hard shadows that darken the floor to 1 − 0.55 of its colour (the
  // WebGL2 darkening pass), and their edges moved with the light.
  // The world view only (the views below start at y ≈ 410).
  const world = [215, 60, Math.floor(1280 * 0.6), 400];
  const edgesA = shadowEdges(a, world, 0.45);
  const edgesB = shadowEdges(b, world, 0.45);
  assert(edgesA.n > 100 && edgesB.n > 100, `no 45 % shadow edges on the floor (${edgesA.n}, ${edgesB.n})`);
  assert(
    Math.hypot(edgesA.x - edgesB.x, edgesA.y - edgesB.y) > 20,
    `the shadow did not move (${edgesA.x},${edgesA.y} -> ${edgesB.x},${edgesB.y})`,
  );
  const qb = findMarker(b, IMAGE_COLOR, region);
  assert(qb.n > 30, "q is not drawn for the second light");
  assert(Math.hypot(qa.x - qb.x, qa.y - qb.y) > 20, `q did not move (${qa.x},${qa.y} -> ${qb.x},${qb.y})`);
  assert(differingFraction(a, b) > 0.02, "moving the light did not change the picture");
  const link = await hash(page);
  assert(link.includes("light=-3,2.5,-1") && link.includes("n=1"), `link not kept: ${link}`);
});

await test("the shadow lesson's general case opens by deep link: a directional light on a wall", async () => {
  const region = [215, 40, Math.floor(1280 * 0.6), 420];
  await openLesson(page, "#shadow?light=1.5,5,1&n=1", 3);
  const floor = await shot(page);
  await openLesson(page, "#shadow?light=4,2,0.5,0&plane=1,0,0,3.5&n=1", 3);
  const wall = await shot(page);
  // The followed corner's shadow point q is drawn on the wall, and the picture is another.
  const q = findMarker(wall, IMAGE_COLOR, region);
  assert(q.n > 30, `the shadow point q is not drawn on the wall (${q.n})`);
  assert(differingFraction(floor, wall) > 0.05, "the wall in the sun looks like the floor");
  // The shadow darkens the wall as it darkens the floor: to 1 − 0.55 of its colour.
  const edges = shadowEdges(wall, [215, 60, Math.floor(1280 * 0.6), 400], 0.45);
  assert(edges.n > 30, `no 45 % shadow edges on the wall (${edges.n})`);
  const link = await hash(page);
  assert(link.includes("light=4,2,0.5,0") && link.includes("plane=1,0,0,3.5"), `link not kept: ${link}`);
});

await test("the shading lesson opens by deep link, and a link with a directional light changes it", async () => {
  await openLesson(page, "#shading?level=4&mode=phong&pick=sphere,0,-60", 4);
  const one = await shot(page);
  await openLesson(page, "#shading?level=4&mode=phong&pick=sphere,0,-60&l1=point&l2=dir&l2d=-1,0.2,0.3", 4);
  const two = await shot(page);
  const brightness = (png) => {
    let sum = 0;
    for (let i = 0; i < png.data.length; i += 4) sum += png.data[i] + png.data[i + 1] + png.data[i + 2];
    return sum;
  };
  assert(differingFraction(one, two) > 0.02, "the directional light did not change the picture");
  assert(brightness(two) > brightness(one), "the directional light did not brighten the picture");
  assert((await hash(page)).includes("l2=dir"), "the light is not in the link");
});

await test("the ortho, frustum, oblique, instances and robot lessons open by deep link, draw, and keep their state", async () => {
  const links = [
    "#instances?part=table&i1=cube,3,0.2,2,0,15,0,0,1.6,0&i2=sphere,0.5,0.5,0.5,0,0,0,-1,2,0&sel=2&angle=0&speed=90&play=0&r=0.45&model=tree&x0=-3&dx=0&yaw=30&pitch=25&dist=13",
    "#instances?part=car&angle=500&speed=90&play=0&r=0.5&model=flat&x0=-3&dx=1.5&yaw=30&pitch=25&dist=13",
    "#robot?theta=-40&phi=50&psi=-60&shape=cyl&axes=1&sel=upper&step=5&trav=10&slide=0&yaw=40&pitch=18&dist=21",
    "#ortho?l=-3&r=2&b=-1.5&t=1.5&n=1&f=8&step=2&m=0.5&anim=0&track=c8&yaw=50&pitch=22&dist=11",
    "#frustum?mode=perspective&fovy=60&aspect=1.33&n=1&f=6&step=4&m=0.6&track=c7&yaw=60&pitch=20&dist=12",
    "#oblique?theta=54.74&phi=54.74&step=4&m=0.5&track=c8&yaw=40&pitch=20&dist=12",
  ];
  let previous = null;
  for (const link of links) {
    await openLesson(page, link, 2);
    const picture = await shot(page);
    if (previous) assert(differingFraction(previous, picture) > 0.02, `${link} looks like the previous lesson`);
    previous = picture;
    const now = await hash(page);
    const expected = link.includes("part=car") ? link.replace(/i1=[^&]*&i2=[^&]*&/, "") : link;
    // The car link has no rows, so the default table rows are written back: compare the keys given.
    for (const pair of expected.slice(expected.indexOf("?") + 1).split("&")) {
      assert(now.includes(pair), `${pair} lost: ${now}`);
    }
  }
  assert(findColor(previous, IMAGE_COLOR).count > 40, "the followed vertex is not drawn");
});

await test("the particles lesson opens by deep link at the link's step, draws its particles and keeps its state", async () => {
  const start = "#particles?n=3000&seed=7&dt=0.01&int=verlet&gravity=1&g=0,-9.81,0&spring=0&ground=1&e=0.7&emit=box&ec=0,3,0&es=2&speed=0&arrows=0";
  await openLesson(page, start + "&steps=0", 1);
  const atRest = await shot(page);
  // Particles at rest are drawn in the ramp's first colour (blue).
  assert(findColor(atRest, [63, 124, 243]).count > 200, "the particles are not drawn");
  await openLesson(page, start + "&steps=120", 1);
  await page.waitForFunction(() => decodeURIComponent(window.location.hash).includes("steps=120"), null, { timeout: 30_000 });
  await page.waitForTimeout(1500);
  const fallen = await shot(page);
  assert(differingFraction(atRest, fallen) > 0.01, "120 steps later the particles have not moved");
  const now = await hash(page);
  for (const pair of (start + "&steps=120").slice(start.indexOf("?") + 1).split("&")) {
    assert(now.includes(pair), `${pair} lost: ${now}`);
  }
});

await test("an exercise deep link opens it, an answer is checked, and the progress survives a reload", async () => {
  await openLesson(page, "#perspective?ex=image_point&seed=12", 1);
  await page.waitForFunction(() => decodeURIComponent(window.location.hash).includes("ex=image_point&seed=12"), null, { timeout: 30_000 });
  const wrong = JSON.parse(await page.evaluate(() => window.lousaHandle.answerExercise("[0, 0, 0]")));
  assert(wrong.correct === false && typeof wrong.feedback === "string", `a wrong answer: ${JSON.stringify(wrong)}`);
  const shown = JSON.parse(await page.evaluate(() => window.lousaHandle.answerExercise("not json")));
  assert(typeof shown.error === "string", "unreadable JSON is reported");
  // The attempt is recorded (what is right is tested natively, in tests/it/ui.rs and tests/it/cli.rs).
  const before = JSON.parse(await page.evaluate(() => window.lousaHandle.appProgress()));
  assert(before.records["perspective/image_point"].tried === 1, `one attempt recorded: ${JSON.stringify(before)}`);
  await page.reload();
  await page.waitForFunction(() => window.lousaHandle && window.lousaHandle.picturesDrawn() >= 1, null, { timeout: 60_000 });
  const after = JSON.parse(await page.evaluate(() => window.lousaHandle.appProgress()));
  assert(after.records["perspective/image_point"]?.tried === 1, `the progress did not survive the reload: ${JSON.stringify(after)}`);
});

await test("the copied link is the whole address, and the language travels in it, is remembered and names the page", async () => {
  await openLesson(page, "#shadow?n=4&lang=en", 1);
  const copied = await page.evaluate(() => window.lousaHandle.linkToCopy());
  assert(copied.startsWith(`${baseUrl}/#shadow?`) && copied.includes("lang=en"), `copied: ${copied}`);
  const english = await page.evaluate(() => [document.title, document.documentElement.lang]);
  assert(english[0] === "Lousa — interactive computer graphics" && english[1] === "en", `page: ${english}`);
  await page.reload();
  await page.waitForFunction(() => window.lousaHandle && window.lousaHandle.picturesDrawn() >= 1, null, { timeout: 60_000 });
  assert((await hash(page)).includes("lang=en"), "lang=en lost in a reload");
  // A fresh page with a link without a language opens in the one chosen last time.
  const fresh = await newPage(context);
  await openLesson(fresh, "#robot", 1);
  await fresh.waitForFunction(() => decodeURIComponent(window.location.hash).includes("lang=en"), null, { timeout: 30_000 });
  assert((await fresh.evaluate(() => document.title)) === "Lousa — interactive computer graphics", "the title did not follow");
  await fresh.close();
  // Back to Portuguese for the tests after this one.
  await openLesson(page, "#robot?lang=pt", 1);
  const portuguese = await page.evaluate(() => [document.title, document.documentElement.lang, localStorage.getItem("lousa.lang")]);
  assert(portuguese[0] === "Lousa — computação gráfica interativa" && portuguese[1] === "pt-BR" && portuguese[2] === "pt", `page: ${portuguese}`);
});

await test("the console has no errors and nothing left the page's origin", async () => {
  assert(page.errors.length === 0, page.errors.join("\n"));
  assert(requestedPaths.some((p) => /^\/lousa_bg\.[0-9a-f]{12}\.wasm$/.test(p)), "the wasm module was not loaded from this origin");
});

/** One finger from `from` to `to` in `steps` moves (CDP touch events). */
async function swipe(cdp, page, from, to, steps = 8) {
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [from] });
  for (let i = 1; i <= steps; i++) {
    const t = i / steps;
    const at = { x: from.x + (to.x - from.x) * t, y: from.y + (to.y - from.y) * t };
    await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [at] });
    await page.waitForTimeout(30);
  }
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await page.waitForTimeout(400);
}

async function tap(cdp, page, at) {
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [at] });
  await page.waitForTimeout(50);
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await page.waitForTimeout(300);
}

/** The accessibility mirror's elements of a role: their names, values and rectangles. */
async function mirrored(page, role) {
  return page.evaluate((role) => {
    return [...document.querySelectorAll(`#lousa-a11y [role="${role}"]`)].map((e) => {
      const r = e.getBoundingClientRect();
      return {
        label: e.getAttribute("aria-label") ?? e.textContent,
        value: e.getAttribute("aria-valuenow"),
        min: e.getAttribute("aria-valuemin"),
        max: e.getAttribute("aria-valuemax"),
        rect: { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height },
        node: e.getAttribute("data-lousa-node"),
      };
    });
  }, role);
}

await test("a phone-sized touch screen draws the lesson; a tap takes a view and one finger then turns it", async () => {
  const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
  const mobile = await newPage(phone);
  await openLesson(mobile, DEFAULT_LINK);
  const picture = await shot(mobile);
  assert(findColor(picture, IMAGE_COLOR).count > 100, "p' is not drawn on the phone");
  const before = await hash(mobile);
  const cdp = await phone.newCDPSession(mobile);
  // A first touch tells egui this is a touch screen; a tap then takes the world view.
  await tap(cdp, mobile, { x: 60, y: 150 });
  await tap(cdp, mobile, { x: 60, y: 150 });
  // One finger across the empty top-left part of the world view.
  await swipe(cdp, mobile, { x: 60, y: 150 }, { x: 156, y: 166 });
  const after = await hash(mobile);
  assert(after !== before && /yaw=/.test(after), `touch did not turn the view: ${before} -> ${after}`);
  assert(mobile.errors.length === 0, mobile.errors.join("\n"));
  await phone.close();
});

await test("on a phone a vertical swipe on a view scrolls the page instead of turning the view", async () => {
  const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, isMobile: true, hasTouch: true });
  const mobile = await newPage(phone);
  await openLesson(mobile, DEFAULT_LINK);
  const cdp = await phone.newCDPSession(mobile);
  // A phone says "(pointer: coarse)" and the app knows from the start; the emulated one may
  // not, so a first tap (on the top bar's empty corner) tells egui a finger is there.
  const coarse = await mobile.evaluate(() => matchMedia("(pointer: coarse)").matches);
  if (!coarse) await tap(cdp, mobile, { x: 386, y: 4 });
  const viewsBefore = await mirrored(mobile, "img");
  assert(viewsBefore.length >= 1, "the views are not in the accessibility mirror");
  const before = await hash(mobile);
  await swipe(cdp, mobile, { x: 200, y: 300 }, { x: 200, y: 60 }, 10);
  await mobile.waitForTimeout(600);
  const viewsAfter = await mirrored(mobile, "img");
  const moved = viewsBefore[0].rect.top - viewsAfter[0].rect.top;
  assert(moved > 80, `the page did not scroll: the first view moved ${moved} px`);
  const after = await hash(mobile);
  assert(!/yaw=/.test(after) || after === before, `the swipe turned the view: ${before} -> ${after}`);
  // Nothing is cut at the right edge of a 360 px phone either.
  await mobile.setViewportSize({ width: 360, height: 780 });
  await mobile.waitForTimeout(800);
  for (const role of ["img", "slider", "table"]) {
    for (const e of await mirrored(mobile, role)) {
      assert(e.rect.right <= 360.5, `a ${role} (${e.label}) ends at ${e.rect.right} px on a 360 px phone`);
    }
  }
  assert(mobile.errors.length === 0, mobile.errors.join("\n"));
  await phone.close();
});

await test("the accessibility mirror exposes the views, the matrices and every slider with its value, and acts on them", async () => {
  const desk = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  const p = await newPage(desk);
  await openLesson(p, "#perspective?d=-2&p=1,0.5,-4&step=2&lang=en");
  const sliders = await mirrored(p, "slider");
  assert(sliders.length >= 1, "no slider in the mirror");
  for (const s of sliders) {
    assert(s.label && s.label.length > 0, `a slider without a name: ${JSON.stringify(s)}`);
    assert(Number.isFinite(Number(s.value)) && Number.isFinite(Number(s.min)) && Number.isFinite(Number(s.max)), `slider values: ${JSON.stringify(s)}`);
    assert(s.rect.width > 20 && s.rect.height > 5, `a slider is not laid over its widget: ${JSON.stringify(s.rect)}`);
  }
  const views = await mirrored(p, "img");
  assert(views.length === 4, `views in the mirror: ${views.length}`);
  assert(views.some((v) => /p['′] = \(0\.50, 0\.25, -2\.00\)/.test(v.label)), `no view describes p′: ${views.map((v) => v.label).join(" | ")}`);
  const tables = await mirrored(p, "table");
  assert(tables.length >= 2, `matrix tables in the mirror: ${tables.length}`);
  const cells = await p.evaluate(() => document.querySelectorAll('#lousa-a11y [role="table"] [role="cell"]').length);
  assert(cells >= 16, `cells inside the tables: ${cells}`);
  // A button of the mirror does what the widget does: "Back" steps the chain.
  const forward = await p.evaluate(() => {
    const b = [...document.querySelectorAll('#lousa-a11y [role="button"]')].find((e) => (e.getAttribute("aria-label") ?? "").includes("Back"));
    if (!b) return false;
    b.dispatchEvent(new MouseEvent("click", { bubbles: true }));
    return true;
  });
  assert(forward, "no Back button in the mirror");
  await p.waitForFunction(() => decodeURIComponent(location.hash).includes("step=1"), null, { timeout: 10_000 });
  // A slider takes the arrow keys.
  const d = sliders.find((s) => s.label.startsWith("d"));
  assert(d, `no slider for d: ${sliders.map((s) => s.label).join(", ")}`);
  await p.evaluate((node) => {
    const e = document.querySelector(`#lousa-a11y [data-lousa-node="${node}"]`);
    e.dispatchEvent(new KeyboardEvent("keydown", { key: "ArrowRight", bubbles: true }));
  }, d.node);
  await p.waitForFunction(() => !decodeURIComponent(location.hash).includes("d=-2&"), null, { timeout: 10_000 });
  assert(p.errors.length === 0, p.errors.join("\n"));
  await desk.close();
});

await test("presenter mode: in every lesson at 1280×720 the large view, the chain and its matrix lie inside the window", async () => {
  const room = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const p = await newPage(room);
  const lessons = ["perspective", "shadow", "ortho", "frustum", "oblique", "instances", "robot", "shading", "particles"];
  for (const lesson of lessons) {
    await openLesson(p, `#${lesson}?present=1&lang=en`, 1);
    const inside = (r) => r.left >= -0.5 && r.top >= -0.5 && r.right <= 1280.5 && r.bottom <= 720.5;
    const views = await mirrored(p, "img");
    assert(views.length === 1, `${lesson}: ${views.length} views in presenter mode`);
    assert(inside(views[0].rect) && views[0].rect.width > 500, `${lesson}: the view ${JSON.stringify(views[0].rect)}`);
    const tables = await mirrored(p, "table");
    assert(tables.length >= 1, `${lesson}: no matrix beside the view`);
    for (const t of tables) assert(inside(t.rect), `${lesson}: the matrix ${t.label} at ${JSON.stringify(t.rect)} is cut`);
    // The view's background is light too: most of a strip under its title is light.
    const picture = await shot(p);
    const r = views[0].rect;
    let light = 0;
    let all = 0;
    for (let y = Math.round(r.top) + 60; y < Math.round(r.top) + 90; y += 3) {
      for (let x = Math.round(r.left) + 4; x < Math.round(r.right) - 4; x += 5) {
        const i = (y * picture.width + x) * 4;
        all += 1;
        if (picture.data[i] + picture.data[i + 1] + picture.data[i + 2] > 3 * 190) light += 1;
      }
    }
    assert(light > all / 2, `${lesson}: the view's background is not light (${light} of ${all})`);
    assert((await hash(p)).includes("present=1"), `${lesson}: the link lost present=1`);
  }
  // Esc leaves presenter mode, and the link says so.
  await p.keyboard.press("Escape");
  await p.waitForFunction(() => !location.hash.includes("present=1"), null, { timeout: 10_000 });
  assert(p.errors.length === 0, p.errors.join("\n"));
  await room.close();
});

await test("after one visit the lesson opens offline, and a new build replaces the old one at the next load", async () => {
  // A copy of dist/ on its own origin, so that a "new build" can be written into it.
  const copy = fs.mkdtempSync(path.join(os.tmpdir(), "lousa-pwa-"));
  fs.cpSync(distDir, copy, { recursive: true });
  const pwa = await startServer(copy);
  const origin = `http://127.0.0.1:${pwa.address().port}`;
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const p = await ctx.newPage();
  const drawn = () => p.waitForFunction(() => window.lousaHandle && window.lousaHandle.picturesDrawn() >= 1, null, { timeout: 60_000 });
  await p.goto(`${origin}/#shadow?n=4`);
  await drawn();
  const manifest = await p.evaluate(async () => (await (await fetch(document.querySelector('link[rel="manifest"]').href)).json()).display);
  assert(manifest === "standalone", `manifest display: ${manifest}`);
  await p.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 60_000 });
  const firstCaches = await p.evaluate(async () => (await caches.keys()).filter((k) => k.startsWith("lousa-")));
  assert(firstCaches.length === 1, `caches: ${firstCaches}`);
  await ctx.setOffline(true);
  await p.reload();
  await drawn();
  assert((await hash(p)).startsWith("#shadow"), "the offline reload lost the link");
  // A new build: another id in the worker, a changed page.
  const worker = fs.readFileSync(path.join(copy, "sw.js"), "utf8");
  const build = worker.match(/const BUILD = "([^"]+)"/)[1];
  fs.writeFileSync(path.join(copy, "sw.js"), worker.replace(`const BUILD = "${build}"`, `const BUILD = "${build}-next"`));
  const page = fs.readFileSync(path.join(copy, "index.html"), "utf8");
  fs.writeFileSync(path.join(copy, "index.html"), page.replace("<head>", '<head>\n  <meta name="lousa-build" content="next">'));
  await ctx.setOffline(false);
  await p.reload();
  await drawn();
  const marker = await p.evaluate(() => document.querySelector('meta[name="lousa-build"]')?.content ?? null);
  assert(marker === "next", "the reload after a new build still showed the old page");
  await p.waitForFunction(
    (old) => caches.keys().then((keys) => keys.includes(`${old}-next`) && !keys.includes(old)),
    firstCaches[0],
    { timeout: 60_000 },
  );
  await ctx.close();
  pwa.close();
  fs.rmSync(copy, { recursive: true, force: true });
});

await test("embedded in a course page: the host drives the views with postMessage and hears their state and exercises; other origins are ignored", async () => {
  const hostServer = await startServer();
  const hostOrigin = `http://127.0.0.1:${hostServer.address().port}`;
  const otherServer = await startServer();
  const otherOrigin = `http://127.0.0.1:${otherServer.address().port}`;
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  // Plain pages: the host is on another origin by design (newPage would flag its requests).
  const p = await ctx.newPage();
  const appFrame = (page, id) => page.frames().find((f) => f.url().startsWith(baseUrl) && f.url().includes(`#${id}`));
  const frameHash = async (page, id) => decodeURIComponent(await appFrame(page, id).evaluate(() => location.hash));
  await p.goto(`${hostOrigin}/web/embed.html?app=${encodeURIComponent(baseUrl + "/")}`);
  await p.waitForFunction(() => window.lousaMessages.filter((m) => m.type === "lousa:state").length >= 2, null, { timeout: 60_000 });
  for (const id of ["shadow", "perspective"]) {
    const frame = appFrame(p, id);
    await frame.waitForFunction(() => window.lousaHandle && window.lousaHandle.picturesDrawn() >= 1, null, { timeout: 60_000 });
    const views = await frame.evaluate(() => document.querySelectorAll('#lousa-a11y [role="img"]').length);
    assert(views === 1, `${id}: ${views} views in embed mode`);
  }
  // The host sets a state.
  await p.click("#light_low");
  await p.waitForFunction(() => window.lousaMessages.some((m) => m.from === "shadow" && m.type === "lousa:state" && decodeURIComponent(m.link).includes("light=3,1.8,0.5")), null, { timeout: 20_000 });
  const shadowHash = await frameHash(p, "shadow");
  assert(shadowHash.includes("light=3,1.8,0.5") && shadowHash.includes("embed=1"), `the frame's link: ${shadowHash}`);
  // The host asks for it.
  const before = await p.evaluate(() => window.lousaMessages.length);
  await p.click("#shadow_state");
  await p.waitForFunction((n) => window.lousaMessages.length > n, before, { timeout: 10_000 });
  // Messages of another shape do nothing.
  await p.evaluate((origin) => {
    const w = document.getElementById("shadow").contentWindow;
    w.postMessage("lousa:set", origin);
    w.postMessage({ type: "lousa:set" }, origin);
    w.postMessage({ type: "lousa:reload", link: "#robot" }, origin);
  }, baseUrl);
  await p.waitForTimeout(1000);
  assert((await frameHash(p, "shadow")).startsWith("#shadow?"), "a malformed message changed the frame");
  // An exercise checked inside a frame is reported to the host.
  await p.evaluate(({ app, host }) => {
    document.getElementById("perspective").src = `${app}/#perspective?ex=image_point&seed=12&embed=1&host=${encodeURIComponent(host)}`;
  }, { app: baseUrl, host: hostOrigin });
  await p.waitForFunction(() => window.lousaMessages.some((m) => m.from === "perspective" && m.type === "lousa:state" && decodeURIComponent(m.link).includes("ex=image_point")), null, { timeout: 60_000 });
  await appFrame(p, "perspective").evaluate(() => window.lousaHandle.answerExercise("[0, 0, 0]"));
  await p.waitForFunction(() => window.lousaMessages.some((m) => m.type === "lousa:exercise"), null, { timeout: 10_000 });
  const exercise = await p.evaluate(() => window.lousaMessages.find((m) => m.type === "lousa:exercise"));
  assert(exercise.lesson === "perspective" && exercise.id === "image_point" && exercise.seed === 12 && exercise.correct === false, JSON.stringify(exercise));
  // A page on another origin, embedding frames that name the first host, is not obeyed.
  const other = await ctx.newPage();
  await other.goto(`${otherOrigin}/web/embed.html?app=${encodeURIComponent(baseUrl + "/")}&host=${encodeURIComponent(hostOrigin)}`);
  const foreign = () => appFrame(other, "shadow");
  await other.waitForFunction(() => [...document.querySelectorAll("iframe")].length === 2, null, { timeout: 10_000 });
  for (let i = 0; i < 120 && !(foreign() && (await foreign().evaluate(() => window.lousaHandle?.picturesDrawn() ?? 0)) >= 1); i++) await other.waitForTimeout(250);
  await other.click("#light_low");
  await other.waitForTimeout(1500);
  const untouched = await frameHash(other, "shadow");
  assert(untouched.includes("light=1.5,5,1") && !untouched.includes("light=3,1.8"), `another origin drove the frame: ${untouched}`);
  assert((await other.evaluate(() => window.lousaMessages.length)) === 0, "the frame talked to another origin");
  await ctx.close();
  hostServer.close();
  otherServer.close();
});

await test("a panic shows a readable message instead of a frozen canvas", async () => {
  const crashing = await context.newPage();
  await openLesson(crashing, DEFAULT_LINK);
  await crashing.evaluate(() => {
    try {
      window.lousaHandle.panicForTest();
    } catch (_) {
      // The trap surfaces here; the page must notice the panic on its own.
    }
  });
  await crashing.waitForFunction(() => window.lousaProblem === "panic", null, { timeout: 5_000 });
  const text = await crashing.textContent("#problem");
  assert(text.includes("erro interno") && text.includes("deliberate panic"), `unexpected message: ${text}`);
  await crashing.close();
});

await test("a lost GPU context comes back: the same state draws again without a reload", async () => {
  const losing = await newPage(context);
  await openLesson(losing, DEFAULT_LINK);
  const before = await shot(losing);
  const link = await hash(losing);
  await losing.evaluate(() => {
    const gl = document.getElementById("lousa_canvas").getContext("webgl2");
    window.lousaLoseContext = gl.getExtension("WEBGL_lose_context");
    window.lousaLoseContext.loseContext();
  });
  await losing.waitForTimeout(500);
  await losing.evaluate(() => window.lousaLoseContext.restoreContext());
  await losing.waitForFunction(() => window.lousaRestarts === 1 && window.lousaHandle.picturesDrawn() >= 1, null, { timeout: 60_000 });
  await losing.waitForTimeout(1500);
  assert((await losing.evaluate(() => window.lousaProblem ?? null)) === null, "the page gave up on the context");
  assert((await hash(losing)) === link, `the state changed: ${link} -> ${await hash(losing)}`);
  const after = await shot(losing);
  let differing = 0;
  for (let i = 0; i < before.data.length; i += 4) {
    if (Math.abs(before.data[i] - after.data[i]) + Math.abs(before.data[i + 1] - after.data[i + 1]) + Math.abs(before.data[i + 2] - after.data[i + 2]) > 60) differing += 1;
  }
  const share = differing / (before.width * before.height);
  assert(share < 0.03, `the picture after the restore differs in ${(share * 100).toFixed(1)} % of the pixels`);
  assert(findColor(after, IMAGE_COLOR).count > 100, "p' is not drawn after the restore");
  await losing.close();
});

await test("a GPU context that does not come back offers a reload", async () => {
  const losing = await context.newPage();
  await openLesson(losing, DEFAULT_LINK);
  await losing.evaluate(() => {
    const gl = document.getElementById("lousa_canvas").getContext("webgl2");
    gl.getExtension("WEBGL_lose_context").loseContext();
  });
  await losing.waitForFunction(() => window.lousaProblem === "contextLost", null, { timeout: 20_000 });
  assert(await losing.isVisible("#problem_reload"), "no reload button");
  await losing.close();
});

await context.close();
await codePageTests({ test, assert, browser, decode });
await browser.close();

await test("a browser without WebGL2 (and without WebGPU) gets an explanation", async () => {
  const noGl = await chromium.launch({ executablePath, args: [...chromiumArgs, "--disable-webgl", "--disable-webgl2", "--disable-3d-apis"], headless: true });
  const plain = await noGl.newPage();
  await plain.goto(baseUrl + "/" + DEFAULT_LINK);
  await plain.waitForFunction(() => window.lousaProblem !== undefined, null, { timeout: 20_000 });
  assert((await plain.evaluate(() => window.lousaProblem)) === "noGpu", "wrong problem reported");
  const text = await plain.textContent("#problem");
  assert(text.includes("WebGL2"), `unexpected message: ${text}`);
  assert(await plain.isVisible("#problem"), "the message is not visible");
  await noGl.close();
});

server.close();
const failed = results.filter((r) => !r.ok);
console.log(`\n${results.length - failed.length} passed, ${failed.length} failed`);
process.exit(failed.length ? 1 : 0);
