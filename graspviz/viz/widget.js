// graspviz MeshcatWidget front end (anywidget ESM; viewer_extras.js is prepended to it).
//
// Hosts meshcat's own MeshCat.Viewer and feeds it the msgpack commands meshcat-python
// produces, received as binary buffers of custom widget messages.
//
// * The 850 KB viewer bundle is fetched ONCE per page from the kernel (custom message)
//   and evaluated in a private function scope, so RequireJS/AMD on classic pages never
//   sees it and it is never part of the saved widget state.
// * Every view announces itself ("ready") and gets the whole cached scene replayed:
//   Voila runs the notebook before the page connects.
// * After the first frame rendered with batch N applied, the view sets
//   data-graspviz-update="N" on its .graspviz-viewer element (latency measurements).
// * The `camera` trait frames a bounding sphere (graspvizExtras.frame); a new `seq`
//   reframes even when the sphere did not change (the reset-view button).
// * With the `report_scene` trait on, or "graspviz-test" in the page's query string, the
//   view sends the paths of its scene tree under /meshcat to Python after every batch it
//   rendered; Python answers with a "scene_report" message (its comparison with the
//   current Scene), which the view writes into data-graspviz-scene (JSON) for tests.
// * Frames on demand: the view requests an animation frame only when meshcat marks it
//   dirty or an animation plays, so an idle page costs no CPU.
// * On a software WebGL renderer (no GPU) the view draws without multisampling, the
//   costliest part of a software frame; data-graspviz-renderer names the renderer.

const G = globalThis;
const LIB_KEY = "__graspvizMeshCat";

function libraryState() {
  if (!G[LIB_KEY]) {
    let resolve;
    let reject;
    const promise = new Promise((res, rej) => {
      resolve = res;
      reject = rej;
    });
    G[LIB_KEY] = { promise, resolve, reject, requested: false, loaded: false, lib: null };
  }
  return G[LIB_KEY];
}

function evaluateBundle(source) {
  // UMD bundle: with `module`/`exports` in scope it assigns module.exports and touches
  // no global; `define`/`require` are shadowed so an AMD loader is never used.
  const module = { exports: {} };
  const fn = new Function("module", "exports", "define", "require", source);
  fn(module, module.exports, undefined, undefined);
  return module.exports;
}

function asUint8(buffer) {
  // ipywidgets hands buffers over as DataView (or ArrayBuffer); meshcat's msgpack
  // decoder wants a Uint8Array of its own (copy: offset 0, exact length).
  if (buffer instanceof ArrayBuffer) return new Uint8Array(buffer.slice(0));
  return new Uint8Array(buffer.buffer, buffer.byteOffset, buffer.byteLength).slice();
}

function newId() {
  return Math.random().toString(36).slice(2) + Date.now().toString(36);
}

function testMode() {
  try {
    return new URLSearchParams(G.location ? G.location.search : "").has("graspviz-test");
  } catch (err) {
    return false;
  }
}

function render({ model, el }) {
  const viewId = newId();
  const state = libraryState();
  let viewer = null;
  let disposed = false;
  let raf = 0;
  let pendingUpdate = null;
  let appliedUpdate = -1;
  let requestedLibrary = false;
  let reportPending = false;
  let lastReport = "";
  let recheck = 0;
  let cameraSeq = null;
  const queue = [];
  const reporting = () => model.get("report_scene") || testMode();

  const wrapper = document.createElement("div");
  wrapper.className = "graspviz-viewer";
  // position: relative so meshcat's absolutely-positioned controls stay inside.
  wrapper.style.position = "relative";
  wrapper.style.width = "100%";
  wrapper.style.height = model.get("height") || "480px";
  wrapper.dataset.graspvizCreated = String(model.get("created_ms") || 0);
  wrapper.style.overflow = "hidden";
  const pane = document.createElement("div");
  pane.className = "graspviz-pane";
  pane.style.width = "100%";
  pane.style.height = "100%";
  wrapper.appendChild(pane);
  el.appendChild(wrapper);

  const onHeight = () => {
    wrapper.style.height = model.get("height") || "480px";
  };
  model.on("change:height", onHeight);


  let userMoved = false; // the student turned, zoomed or panned since the last framing
  function applyCamera(force) {
    const cam = model.get("camera") || {};
    if (!viewer || !cam.center) return;
    if (!force && cam.seq === cameraSeq) return;
    cameraSeq = cam.seq;
    userMoved = false;
    graspvizExtras.frame(viewer, cam);
    wrapper.dataset.graspvizCamera = String(cam.seq); // the framing applied (tests wait on it)
  }
  const onCamera = () => applyCamera(false);
  model.on("change:camera", onCamera);

  function sendReport(force) {
    if (!viewer || disposed) return;
    const paths = graspvizExtras.scenePaths(viewer);
    const key = JSON.stringify(paths) + "@" + appliedUpdate;
    if (!force && key === lastReport) return;
    lastReport = key;
    model.send({ type: "scene_paths", view_id: viewId, update_id: appliedUpdate,
                 objects: paths.objects, nodes: paths.nodes,
                 sent_ms: performance.timeOrigin + performance.now() });
  }

  function applyBatch(msg, buffers) {
    for (const b of buffers) {
      try {
        viewer.handle_command_bytearray(asUint8(b));
      } catch (err) {
        console.error("graspviz: meshcat command failed", err);
      }
    }
    const band = graspvizExtras.statusBand(viewer);
    graspvizExtras.styleLabels(viewer);
    if (msg.replay) applyCamera(true); // a replayed camera property must not win
    // the status lines grew or shrank: frame again below them, unless the student has
    // moved the camera since (their view stays theirs)
    else if (cameraSeq !== null && !userMoved && graspvizExtras.statusBand(viewer) !== band) {
      applyCamera(true);
    }
    pendingUpdate = msg.update_id;
    appliedUpdate = msg.update_id;
    reportPending = reporting();
    viewer.set_dirty();
  }

  // test mode: wrapper.graspvizCapture() renders now and keeps a copy of the frame's pixels
  // in wrapper.graspvizThumb (reading pixels back waits for the frame: only on request).
  // With wrapper.graspvizKeepFrames set, every frame the loop renders keeps its copy, and
  // graspvizCapture() renders again only if the view changed since (a browser test's
  // checks then cost no second render of each frame; latency figures leave it unset).
  let thumbFresh = false;
  const thumb = testMode() ? document.createElement("canvas") : null;
  function keepThumbnail() {
    const src = viewer.renderer.domElement;
    if (!src.width || !src.height) return;
    thumb.width = src.width;
    thumb.height = src.height;
    const ctx = thumb.getContext("2d", { willReadFrequently: true });
    ctx.drawImage(src, 0, 0, thumb.width, thumb.height);
    wrapper.graspvizThumb = ctx.getImageData(0, 0, thumb.width, thumb.height).data;
    wrapper.graspvizFrames = (wrapper.graspvizFrames || 0) + 1;
    thumbFresh = true;
  }

  function renderNow() {
    graspvizExtras.scaleLabels(viewer);
    viewer.render();
    thumbFresh = false;
    if (thumb && wrapper.graspvizKeepFrames) keepThumbnail();
    if (pendingUpdate !== null) {
      const id = pendingUpdate;
      pendingUpdate = null;
      if (wrapper.dataset.graspvizFirstRender === undefined) {
        // Epoch ms of the first frame with content (cold-start measurements).
        wrapper.dataset.graspvizFirstRender = String(performance.timeOrigin + performance.now());
      }
      wrapper.dataset.graspvizUpdate = String(id);
      if (model.get("report_renders")) {
        model.send({ type: "rendered", update_id: id });
      }
    }
  }

  // Frames on demand: one is requested when meshcat marks the view dirty, an animation
  // plays or a scene report is due, so an idle page draws nothing (a continuous loop kept
  // the compositor producing frames, a few per cent of a core per open view).
  function schedule() {
    if (!raf && !disposed && viewer) raf = requestAnimationFrame(frame);
  }

  function frame() {
    raf = 0;
    if (disposed) return;
    if (thumb) {
      wrapper.graspvizTicks = (wrapper.graspvizTicks || 0) + 1;
      wrapper.graspvizState = [viewer.needs_render, pendingUpdate, appliedUpdate,
                               viewer.renderer.getContext().isContextLost()];
    }
    viewer.animator.update();
    if (viewer.needs_render) renderNow();
    if (reportPending) {
      reportPending = false;
      sendReport(false);
      // meshcat may finish loading an object later (textures): look again shortly
      clearTimeout(recheck);
      recheck = setTimeout(() => sendReport(false), 400);
    }
    if (viewer.animator.playing || viewer.needs_render) schedule();
  }

  // meshcat sets needs_render wherever the view changes (commands, orbit controls, its
  // GUI, loaded textures) and starts animations with play(): both request a frame
  function onDemand(viewer) {
    let dirty = Boolean(viewer.needs_render);
    Object.defineProperty(viewer, "needs_render", {
      configurable: true,
      get: () => dirty,
      set: (value) => {
        dirty = value;
        if (value) schedule();
      },
    });
    const play = viewer.animator.play.bind(viewer.animator);
    viewer.animator.play = (...args) => {
      const out = play(...args);
      schedule();
      return out;
    };
  }

  // On a software renderer (a machine without a GPU: SwiftShader, llvmpipe) multisampling is
  // most of each frame's work: draw without it there. A GPU keeps meshcat's antialiasing.
  // The orbit controls listen on the pane, not the canvas, so the renderer can be swapped.
  function withoutSoftwareMultisampling(viewer) {
    const old = viewer.renderer;
    const gl = old.getContext();
    const debug = gl.getExtension("WEBGL_debug_renderer_info");
    const name = String(gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    wrapper.dataset.graspvizRenderer = name;
    if (!/swiftshader|llvmpipe|softpipe|software/i.test(name)) return;
    const renderer = new old.constructor({ antialias: false, alpha: true });
    renderer.shadowMap.enabled = old.shadowMap.enabled;
    renderer.shadowMap.type = old.shadowMap.type;
    renderer.setPixelRatio(old.getPixelRatio());
    old.domElement.replaceWith(renderer.domElement);
    viewer.renderer = renderer;
    old.dispose();
    old.forceContextLoss();  // Chromium caps the WebGL contexts of a page
    wrapper.dataset.graspvizAntialias = "off (software renderer)";
  }

  function start(MeshCat) {
    if (disposed || viewer) return;
    // animate=false: we run (and can stop) the render loop ourselves.
    viewer = new MeshCat.Viewer(pane, false);
    onDemand(viewer);
    withoutSoftwareMultisampling(viewer);
    graspvizExtras.safeDisposal(viewer);
    // The stock viewer sizes itself from window.innerHeight: use the element instead.
    const setSize = viewer.set_3d_pane_size.bind(viewer);
    viewer.set_3d_pane_size = (w, h) => {
      if (disposed) return;
      const width = w === undefined ? pane.clientWidth || 640 : w;
      const height = h === undefined ? pane.clientHeight || 480 : h;
      setSize(width, height);
    };
    viewer.set_3d_pane_size();
    viewer.gui.close(); // meshcat's control panel starts collapsed
    viewer.controls.addEventListener("start", () => { userMoved = true; });
    if (testMode()) {
      // for browser tests only
      const handle = viewer.handle_command.bind(viewer);
      viewer.handle_command = (cmd) => {
        (wrapper.graspvizBatchLog = wrapper.graspvizBatchLog || []).push(
          [appliedUpdate, cmd.type, cmd.path || ""]);
        if (wrapper.graspvizBatchLog.length > 400) wrapper.graspvizBatchLog.shift();
        return handle(cmd);
      };
      wrapper.graspvizViewer = viewer;
      wrapper.graspvizCapture = () => {
        if (!(thumbFresh && wrapper.graspvizKeepFrames && !viewer.needs_render
              && pendingUpdate === null)) {
          renderNow();
          if (!thumbFresh) keepThumbnail();
        }
        return wrapper.graspvizFrames;
      };
    }
    resizeObserver.observe(pane);
    while (queue.length) {
      const [msg, buffers] = queue.shift();
      applyBatch(msg, buffers);
    }
    applyCamera(true);
    schedule();
  }

  const resizeObserver = new ResizeObserver(() => {
    if (viewer && !disposed) {
      const had = pane.dataset.graspvizSized;
      viewer.set_3d_pane_size();
      // a view first drawn while hidden (size 0) frames again once it has a size, and a
      // view whose shape changed frames again for it (unless the student moved the camera)
      if (!had && pane.clientWidth > 0) {
        pane.dataset.graspvizSized = "1";
        applyCamera(true);
      } else if (pane.clientWidth > 0 && !userMoved) {
        applyCamera(true);
      }
    }
  });

  function onMessage(msg, buffers) {
    if (disposed) return;
    if (msg.target && msg.target !== viewId) return;
    if (msg.type === "viewer_js") {
      try {
        const lib = evaluateBundle(new TextDecoder().decode(asUint8(buffers[0])));
        state.lib = lib;
        state.loaded = true;
        state.resolve(lib);
      } catch (err) {
        console.error("graspviz: could not load the meshcat viewer", err);
        state.reject(err);
      }
    } else if (msg.type === "batch") {
      if (viewer) applyBatch(msg, buffers);
      else queue.push([msg, buffers]);
    } else if (msg.type === "report_scene") {
      sendReport(true);
    } else if (msg.type === "download") {
      // "Save HTML" on a served app: the browser saves the page the kernel sent (once per
      // message, however many views of this widget the page shows)
      if (G.__graspvizDownloaded === msg.id) return;
      G.__graspvizDownloaded = msg.id;
      const blob = new Blob([asUint8(buffers[0])], { type: msg.mime || "text/html" });
      const url = URL.createObjectURL(blob);
      const a = document.createElement("a");
      a.href = url;
      a.download = msg.name || "graspviz_scene.html";
      a.style.display = "none";
      document.body.appendChild(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 60000);
    } else if (msg.type === "scene_report") {
      wrapper.dataset.graspvizScene = JSON.stringify(msg.report || {});
    }
  }
  model.on("msg:custom", onMessage);

  // Only the first view on the page asks for the bundle; the others wait for it.
  const needJs = !state.loaded && !state.requested;
  if (needJs) {
    state.requested = true;
    requestedLibrary = true;
  }
  state.promise.then(start, () => {});
  model.send({ type: "ready", view_id: viewId, need_js: needJs });

  return () => {
    disposed = true;
    cancelAnimationFrame(raf);
    clearTimeout(recheck);
    resizeObserver.disconnect();
    model.off("msg:custom", onMessage);
    model.off("change:height", onHeight);
    model.off("change:camera", onCamera);
    if (requestedLibrary && !state.loaded) {
      // We asked for the bundle but are gone before it came: let the next view ask.
      G[LIB_KEY] = undefined;
    }
    if (viewer) {
      // Chromium caps WebGL contexts per page: release ours now.
      try {
        viewer.scene_tree.dispose_recursive();
      } catch (err) {
        /* best effort */
      }
      try {
        viewer.gui.destroy();
      } catch (err) {
        /* best effort */
      }
      viewer.renderer.dispose();
      viewer.renderer.forceContextLoss();
      viewer = null;
    }
    wrapper.remove();
  };
}

export default { render };
