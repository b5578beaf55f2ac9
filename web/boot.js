// Starts Lousa in the page and keeps the page honest: a readable message instead of a blank
// or frozen canvas when there is no WebGL2/WebGPU, when the app panics, or when the GPU
// context is lost. Everything here is served from this origin.

import init, { WebHandle } from "../lousa.js";

const canvas = document.getElementById("lousa_canvas");
const loading = document.getElementById("loading");

const MESSAGES = {
  noGpu: {
    title: "Seu navegador não oferece WebGL2 / No WebGL2 in this browser",
    text:
      "A Lousa desenha as vistas 3D com WebGL2 (ou WebGPU), e este navegador não oferece nenhum dos dois — talvez a aceleração gráfica esteja desligada. " +
      "Tente um navegador atual (Firefox, Chrome, Edge, Safari) com a aceleração de hardware ativada. " +
      "/ Lousa draws its 3D views with WebGL2 (or WebGPU), and this browser offers neither — hardware acceleration may be switched off. " +
      "Try a current browser with hardware acceleration enabled.",
  },
  panic: {
    title: "A Lousa encontrou um erro interno / Lousa hit an internal error",
    text:
      "A aplicação parou para não mostrar resultados errados. Recarregue a página; o link guarda o estado da lição. " +
      "/ The app stopped rather than show wrong results. Reload the page; the link keeps the lesson's state.",
  },
  contextLost: {
    title: "O contexto gráfico foi perdido / The graphics context was lost",
    text:
      "O navegador ou o driver reiniciou a GPU (por exemplo, após suspender o computador). Recarregue a página para continuar do mesmo ponto: o link guarda o estado. " +
      "/ The browser or driver reset the GPU (after sleep, for example). Reload the page to continue where you were: the link keeps the state.",
  },
  startFailed: {
    title: "Não foi possível iniciar a Lousa / Lousa could not start",
    text: "",
  },
};

function showProblem(kind, detail) {
  const message = MESSAGES[kind];
  loading.classList.add("hidden");
  document.getElementById("problem_title").textContent = message.title;
  document.getElementById("problem_text").textContent = message.text || String(detail ?? "");
  if (detail) {
    document.getElementById("problem_stack").textContent = String(detail);
    document.getElementById("problem_details").classList.remove("hidden");
  }
  document.getElementById("problem").classList.remove("hidden");
  document.getElementById("problem").dataset.kind = kind;
  window.lousaProblem = kind;
}

document.getElementById("problem_reload").addEventListener("click", () => window.location.reload());

async function hasGpu() {
  const probe = document.createElement("canvas");
  const gl = probe.getContext("webgl2");
  if (gl) {
    // Given back at once: a second live context costs the GPU process memory and time.
    gl.getExtension("WEBGL_lose_context")?.loseContext();
    return true;
  }
  if (navigator.gpu) {
    try {
      if (await navigator.gpu.requestAdapter()) return true;
    } catch (_) {
      // No adapter: same as no WebGPU.
    }
  }
  return false;
}

// A lost GPU context (a laptop waking up, a GPU reset) is usually given back by the
// browser: the app is then started again on the same canvas at the same link, so the
// student keeps their place. Only when it does not come back is a reload offered.
const CONTEXT_RESTORE_WAIT_MS = 8000;
let restoreTimer = null;
let restarting = false;

canvas.addEventListener("webglcontextlost", (event) => {
  // Asking for the context back: without this the browser never restores it.
  event.preventDefault();
  loading.classList.remove("hidden");
  loading.querySelector("p").innerHTML = "Restaurando os gráficos…<br><span class=\"en\">Restoring the graphics…</span>";
  clearTimeout(restoreTimer);
  restoreTimer = setTimeout(() => showProblem("contextLost"), CONTEXT_RESTORE_WAIT_MS);
});

canvas.addEventListener("webglcontextrestored", async () => {
  clearTimeout(restoreTimer);
  if (restarting || !window.lousaHandle) return;
  restarting = true;
  try {
    // eframe cannot rebuild its device on a restored context: a new runner, same canvas,
    // same link (the address bar holds the state).
    window.lousaHandle.destroy();
    const handle = new WebHandle();
    window.lousaHandle = handle;
    await handle.start(canvas);
    window.lousaRestarts = (window.lousaRestarts ?? 0) + 1;
    loading.classList.add("hidden");
  } catch (error) {
    showProblem("contextLost", error?.message ?? error);
  } finally {
    restarting = false;
  }
});

async function main() {
  // The page's head has started the download; the module compiles as it arrives.
  await init({ module_or_path: window.lousaWasm });
  // Where the start-up time goes (performance marks, read by `cargo xtask measure`).
  performance.mark("lousa-wasm-ready");
  const handle = new WebHandle();
  window.lousaHandle = handle;
  try {
    await handle.start(canvas);
    performance.mark("lousa-app-started");
  } catch (error) {
    // Only now is the browser asked whether it has a GPU at all: a probe before the start
    // would make a second WebGL2 context on every visit, on the way to the first picture.
    showProblem((await hasGpu()) ? "startFailed" : "noGpu", error?.message ?? error);
    return;
  }

  // Hide the spinner once the first 3D picture is drawn; record when that happened.
  const waitForFirstPicture = () => {
    if (handle.picturesDrawn() > 0) {
      window.lousaFirstFrameMs = performance.now();
      loading.classList.add("hidden");
      keepOfflineCopy();
    } else if (!handle.hasPanicked()) {
      requestAnimationFrame(waitForFirstPicture);
    }
  };
  requestAnimationFrame(waitForFirstPicture);
  // A lesson without 3D views (or an app that reports "no GPU" itself) must not stay hidden.
  setTimeout(() => {
    loading.classList.add("hidden");
    keepOfflineCopy();
  }, 8000);

  const pollPanic = setInterval(() => {
    // The handle of the running app (a restored GPU context starts a new one).
    const running = window.lousaHandle;
    if (!restarting && running.hasPanicked()) {
      clearInterval(pollPanic);
      const detail = [running.panicMessage(), running.panicCallstack()].filter(Boolean).join("\n\n");
      showProblem("panic", detail);
    }
  }, 250);
}

main().catch((error) => showProblem("startFailed", error?.message ?? error));

// Offline use and installation: the service worker (dist/sw.js, written by the build) keeps
// this build's files. Not on a page opened from a file, nor where the browser has none.
// Registered once the first picture is up: its installation downloads every file again,
// which would otherwise compete with the start-up.
let offlineCopyAsked = false;
function keepOfflineCopy() {
  if (offlineCopyAsked || !("serviceWorker" in navigator) || !location.protocol.startsWith("http")) return;
  offlineCopyAsked = true;
  navigator.serviceWorker.register("sw.js").catch((error) => console.warn("no offline copy:", error));
}
