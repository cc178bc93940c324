// graspviz's additions to meshcat's viewer, shared by the notebook widget (widget.js is
// appended to this file) and by the standalone page (static_html_from_commands).
//
// * frame(viewer, camera): aim the orbit controls at a bounding sphere and back the
//   camera off until the sphere fits the view (meshcat 0.3.2 has no command for the
//   orbit target; its controls are viewer.controls).
// * styleLabels / scaleLabels: text sprites carrying userData.graspviz_label are redrawn
//   on a canvas sized to their text (dark on a light box) and kept at a fixed height on
//   screen (sizeAttenuation off), so they read at any zoom; those that also carry
//   userData.graspviz_corner (status lines) are hidden and listed in a column of boxes in
//   the view's top-left corner instead.
// * scenePaths(viewer): the viewer's own scene tree under /meshcat, as lists of paths.
// * safeDisposal(viewer): deleting an object never throws half-way (stale geometry).
//
// World coordinates are z-up; meshcat's three.js scene is y-up: (x, y, z) -> (x, z, -y).

var graspvizExtras = (function () {
  const LABEL_FONT_PX = 14; // CSS pixels
  const LABEL_RATIO = 2; // texture pixels per CSS pixel

  function toThree(p) {
    return [Number(p[0]), Number(p[2]), -Number(p[1])];
  }

  // Fraction of the view's half-size left free around a framed box (each side).
  const FRAME_MARGIN = 0.06;
  // Vertical field of view of a framed view (degrees): narrower than meshcat's 75, so that
  // a subject filling the view is seen from further back, without a wide angle's
  // distortion (what is near the camera blown up).
  const FRAME_FOV = 40;

  function statusBand(viewer) {
    // CSS pixels the status lines take at the view's top (they are never drawn over)
    const box = viewer.__graspvizStatus;
    if (!box || box.style.display === "none" || !box.offsetHeight) return 0;
    return box.offsetTop + box.offsetHeight + 4;
  }

  function frame(viewer, cam) {
    // Aim the camera along cam.direction (world, target to camera) at the framed subject:
    // with cam.points ((N, 3) world m; or cam.box's corners, [lo, hi]) centred on screen
    // and as close as lets each point show inside the view below the status lines, else
    // far enough back for the sphere (cam.center, cam.radius) to fit.
    const camera = viewer.camera;
    const controls = viewer.controls;
    if (!camera || !controls || !cam || !cam.center) return;
    let c = toThree(cam.center);
    let d = toThree(cam.direction || [1, -1, 0.8]);
    const n = Math.hypot(d[0], d[1], d[2]) || 1;
    d = d.map((x) => x / n);
    if (cam.points || cam.box) camera.fov = FRAME_FOV;
    const vfov = ((camera.fov || 75) * Math.PI) / 180;
    const aspect = camera.aspect || 1;
    const ty = Math.tan(vfov / 2);
    const tx = ty * aspect;
    const fov = Math.min(vfov, 2 * Math.atan(tx));
    const r = Math.max(Number(cam.radius) || 0.1, 0.02);
    let dist = r / Math.sin(fov / 2);
    const height = (viewer.renderer && viewer.renderer.domElement.clientHeight) || 480;
    // the status lines' band, as a fraction of the view's half-height
    const b = Math.min(statusBand(viewer) / height, 0.4);
    let pts = null;
    if (cam.points && cam.points.length) pts = cam.points;
    else if (cam.box && cam.box.length === 2) {
      const lo = cam.box[0], hi = cam.box[1];
      pts = [];
      for (const X of [lo[0], hi[0]]) for (const Y of [lo[1], hi[1]]) for (const Z of [lo[2], hi[2]]) {
        pts.push([X, Y, Z]);
      }
    }
    if (pts) {
      const P = pts.map(toThree);
      // camera basis (three.js is y-up): right u, up v, back d
      let u = [d[2], 0, -d[0]]; // forward x up, with forward = -d and up = (0, 1, 0)
      const nu = Math.hypot(u[0], u[2]) || 1;
      u = u.map((x) => x / nu);
      const v = [d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2],
                 d[0] * u[1] - d[1] * u[0]];
      const dot = (a, e) => a[0] * e[0] + a[1] * e[1] + a[2] * e[2];
      // the window the points must show in, in tangent units: x within +-hx; y from -yb
      // (the bottom margin) up to yt (below the status lines)
      const hx = tx * (1 - FRAME_MARGIN);
      const yt = ty * (1 - FRAME_MARGIN - 2 * b);
      const yb = ty * (1 - FRAME_MARGIN);
      // never closer than shows min_half (m) above and below the target: a lone small
      // object is not blown up
      const least = Number(cam.min_half || 0.04) / ty;
      c = [0, 1, 2].map((k) => P.reduce((acc, p) => acc + p[k], 0) / P.length);
      for (let round = 0; round < 5; round++) {
        // the distance at which every point shows in the window, seen from c along d ...
        let need = 0;
        for (const p of P) {
          const q = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
          const z = dot(q, d), y = dot(q, v);
          need = Math.max(need, z + Math.abs(dot(q, u)) / hx, z + (y > 0 ? y / yt : -y / yb));
        }
        dist = Math.max(need, least);
        // ... then the target moved so that what shows sits in the window's middle
        let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
        for (const p of P) {
          const q = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
          const depth = dist - dot(q, d);
          const sx = dot(q, u) / depth, sy = dot(q, v) / depth;
          x0 = Math.min(x0, sx); x1 = Math.max(x1, sx);
          y0 = Math.min(y0, sy); y1 = Math.max(y1, sy);
        }
        const mx = ((x0 + x1) / 2) * dist, my = ((y0 + y1) / 2 - (yt - yb) / 2) * dist;
        c = [c[0] + u[0] * mx + v[0] * my, c[1] + u[1] * mx + v[1] * my,
             c[2] + u[2] * mx + v[2] * my];
      }
    }
    controls.target.set(c[0], c[1], c[2]);
    camera.position.set(c[0] + d[0] * dist, c[1] + d[1] * dist, c[2] + d[2] * dist);
    camera.zoom = 1;
    camera.near = Math.max(0.002, dist / 500);
    camera.far = Math.max(20, dist * 20);
    camera.updateProjectionMatrix();
    controls.update();
    viewer.set_dirty();
  }

  function roundRect(ctx, x, y, w, h, r) {
    ctx.beginPath();
    ctx.moveTo(x + r, y);
    ctx.lineTo(x + w - r, y);
    ctx.quadraticCurveTo(x + w, y, x + w, y + r);
    ctx.lineTo(x + w, y + h - r);
    ctx.quadraticCurveTo(x + w, y + h, x + w - r, y + h);
    ctx.lineTo(x + r, y + h);
    ctx.quadraticCurveTo(x, y + h, x, y + h - r);
    ctx.lineTo(x, y + r);
    ctx.quadraticCurveTo(x, y, x + r, y);
    ctx.closePath();
  }

  function styleLabel(sprite) {
    const text = String(sprite.userData.graspviz_label);
    const font = `${LABEL_FONT_PX * LABEL_RATIO}px sans-serif`;
    const canvas = document.createElement("canvas");
    let ctx = canvas.getContext("2d");
    ctx.font = font;
    const pad = 6 * LABEL_RATIO;
    const w = Math.ceil(ctx.measureText(text).width) + 2 * pad;
    const h = Math.ceil(LABEL_FONT_PX * LABEL_RATIO * 1.7);
    canvas.width = w;
    canvas.height = h;
    ctx = canvas.getContext("2d");
    ctx.font = font;
    roundRect(ctx, 1, 1, w - 2, h - 2, 5 * LABEL_RATIO);
    ctx.fillStyle = "rgba(255, 255, 255, 0.88)";
    ctx.fill();
    ctx.lineWidth = LABEL_RATIO;
    ctx.strokeStyle = "rgba(60, 60, 60, 0.7)";
    ctx.stroke();
    ctx.fillStyle = "#111";
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillText(text, w / 2, h / 2 + LABEL_RATIO);
    const map = sprite.material.map;
    if (map) {
      map.image = canvas;
      map.generateMipmaps = false;
      map.minFilter = 1006; // THREE.LinearFilter
      map.needsUpdate = true;
    }
    sprite.material.sizeAttenuation = false;
    sprite.material.depthTest = false;
    sprite.material.needsUpdate = true;
    sprite.renderOrder = 10;
    sprite.userData.graspvizStyled = true;
    sprite.userData.graspvizAspect = w / h;
    sprite.userData.graspvizHeightPx = h / LABEL_RATIO;
  }

  function showStatus(viewer, lines) {
    // status lines (userData.graspviz_corner): a column of boxes in the view's top-left
    // corner, over the canvas, never over the geometry
    const canvas = viewer.renderer && viewer.renderer.domElement;
    const host = canvas && canvas.parentElement;
    if (!host) return;
    let box = viewer.__graspvizStatus;
    if (!box || box.parentElement !== host) {
      box = document.createElement("div");
      box.className = "graspviz-status";
      box.style.cssText = "position:absolute;top:6px;left:6px;max-width:calc(100% - 200px);" +
        "pointer-events:none;z-index:2;font:13px sans-serif;color:#111";
      if (getComputedStyle(host).position === "static") host.style.position = "relative";
      host.appendChild(box);
      viewer.__graspvizStatus = box;
    }
    box.replaceChildren(...lines.map((text) => {
      const line = document.createElement("div");
      line.textContent = text;
      line.style.cssText = "background:rgba(255,255,255,0.88);border:1px solid " +
        "rgba(60,60,60,0.7);border-radius:5px;padding:2px 6px;margin-bottom:3px;" +
        "width:fit-content;max-width:100%;overflow-wrap:anywhere";
      return line;
    }));
    box.style.display = lines.length ? "block" : "none";
  }

  function styleLabels(viewer) {
    const labels = [];
    const status = [];
    viewer.scene.traverse((obj) => {
      if (obj.isSprite && obj.userData && obj.userData.graspviz_label !== undefined) {
        if (obj.userData.graspviz_corner) {
          obj.visible = false; // shown as a status line instead
          status.push([Number(obj.userData.graspviz_order) || 0,
                       String(obj.userData.graspviz_label)]);
          return;
        }
        if (!obj.userData.graspvizStyled) styleLabel(obj);
        labels.push(obj);
      }
    });
    viewer.__graspvizLabels = labels;
    status.sort((a, b) => a[0] - b[0]); // the scene's order: the pipeline's
    showStatus(viewer, status.map((s) => s[1]));
    return labels.length;
  }

  function scaleLabels(viewer) {
    const labels = viewer.__graspvizLabels;
    const camera = viewer.camera;
    if (!labels || !labels.length || !camera || !camera.isPerspectiveCamera) return;
    const height = viewer.renderer.domElement.clientHeight || 480;
    const p11 = 1 / Math.tan((camera.fov * Math.PI) / 360);
    for (const s of labels) {
      const sy = (2 * s.userData.graspvizHeightPx) / (p11 * height * (camera.zoom || 1));
      s.scale.set(sy * s.userData.graspvizAspect, sy, 1);
    }
  }

  function scenePaths(viewer, root) {
    const objects = [];
    const nodes = [];
    const top = viewer.scene_tree.children[root || "meshcat"];
    function walk(node, path) {
      for (const name of Object.keys(node.children)) {
        if (name === "<object>") {
          objects.push(path);
          continue;
        }
        const p = `${path}/${name}`;
        nodes.push(p);
        walk(node.children[name], p);
      }
    }
    if (top) walk(top, `/${root || "meshcat"}`);
    objects.sort();
    nodes.sort();
    return { objects, nodes };
  }

  function disposeObject(object) {
    if (!object) return;
    try {
      if (object.geometry && typeof object.geometry.dispose === "function") {
        object.geometry.dispose();
      }
      const materials = Array.isArray(object.material) ? object.material : [object.material];
      for (const m of materials) {
        if (!m) continue;
        if (m.map && typeof m.map.dispose === "function") m.map.dispose();
        if (typeof m.dispose === "function") m.dispose();
      }
    } catch (err) {
      console.warn("graspviz: could not dispose of", object.name, err);
    }
  }

  // meshcat's SceneNode.dispose_recursive throws on a material whose `map` is no texture
  // (seen with the UR5's Collada meshes); a throw in the middle of a delete left the rest
  // of the deleted robot in the scene. Every view gets this safe version instead.
  function safeDisposal(viewer) {
    const SceneNode = viewer.scene_tree.constructor;
    if (SceneNode.prototype.__graspvizSafe) return;
    SceneNode.prototype.dispose_recursive = function () {
      for (const name of Object.keys(this.children)) this.children[name].dispose_recursive();
      disposeObject(this.object);
    };
    SceneNode.prototype.__graspvizSafe = true;
  }

  return { frame, statusBand, styleLabels, scaleLabels, scenePaths, toThree, safeDisposal };
})();
