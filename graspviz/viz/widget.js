// graspviz MeshcatWidget front end (anywidget ESM).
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

function render({ model, el }) {
  const viewId = newId();
  const state = libraryState();
  let viewer = null;
  let disposed = false;
  let raf = 0;
  let pendingUpdate = null;
  let requestedLibrary = false;
  const queue = [];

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

  function applyBatch(msg, buffers) {
    for (const b of buffers) {
      try {
        viewer.handle_command_bytearray(asUint8(b));
      } catch (err) {
        console.error("graspviz: meshcat command failed", err);
      }
    }
    pendingUpdate = msg.update_id;
    viewer.set_dirty();
  }

  function frame() {
    if (disposed) return;
    raf = requestAnimationFrame(frame);
    viewer.animator.update();
    if (viewer.needs_render) {
      viewer.render();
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
  }

  function start(MeshCat) {
    if (disposed || viewer) return;
    // animate=false: we run (and can stop) the render loop ourselves.
    viewer = new MeshCat.Viewer(pane, false);
    // The stock viewer sizes itself from window.innerHeight: use the element instead.
    const setSize = viewer.set_3d_pane_size.bind(viewer);
    viewer.set_3d_pane_size = (w, h) => {
      if (disposed) return;
      const width = w === undefined ? pane.clientWidth || 640 : w;
      const height = h === undefined ? pane.clientHeight || 480 : h;
      setSize(width, height);
    };
    viewer.set_3d_pane_size();
    resizeObserver.observe(pane);
    while (queue.length) {
      const [msg, buffers] = queue.shift();
      applyBatch(msg, buffers);
    }
    raf = requestAnimationFrame(frame);
  }

  const resizeObserver = new ResizeObserver(() => {
    if (viewer && !disposed) viewer.set_3d_pane_size();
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
    resizeObserver.disconnect();
    model.off("msg:custom", onMessage);
    model.off("change:height", onHeight);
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
