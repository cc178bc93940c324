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

  function frame(viewer, cam) {
    const camera = viewer.camera;
    const controls = viewer.controls;
    if (!camera || !controls || !cam || !cam.center) return;
    const c = toThree(cam.center);
    let d = toThree(cam.direction || [1, -1, 0.8]);
    const n = Math.hypot(d[0], d[1], d[2]) || 1;
    d = d.map((x) => x / n);
    const vfov = ((camera.fov || 75) * Math.PI) / 180;
    const aspect = camera.aspect || 1;
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * aspect);
    const fov = Math.min(vfov, hfov);
    const r = Math.max(Number(cam.radius) || 0.1, 0.02);
    const dist = r / Math.sin(fov / 2);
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

  return { frame, styleLabels, scaleLabels, scenePaths, toThree, safeDisposal };
})();
