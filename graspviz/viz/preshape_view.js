// graspviz PreshapeView front end (anywidget ESM): lesson 02's explorer drawn as SVG.
//
// The `data` trait holds one result of the planar preshape model (graspviz.viz.preshape_view
// .view_data: lengths in mm, angles in degrees) and an update id. Two panels, as in the
// static matplotlib figure: the paper's Figure 3/4 in 3-D (a fixed parallel projection) and
// the wrap seen along the axis. After drawing, in the animation frame that paints it, the
// view writes the id into data-graspviz-drawn (the radius drawn into data-graspviz-radius,
// and when the data arrived, the SVG was built and the frame began, then the kernel's
// compute time, into data-graspviz-timing); an update without a result clears the drawing.
//
// preshape_svg.js (helpers) and preshape_3d.js (the 3-D panel) are prepended to this file.

// -- the wrap seen along the axis ------------------------------------------------------------
function sideView(d, uid) {
  const r = d.radius_mm;
  const box = { x0: -r, x1: r, y0: -r, y1: r };
  const grow = (x, y, h) => {
    box.x0 = Math.min(box.x0, x - h);
    box.x1 = Math.max(box.x1, x + h);
    box.y0 = Math.min(box.y0, y - h);
    box.y1 = Math.max(box.y1, y + h);
  };
  d.palm_x_mm.forEach((x) => grow(x, d.palm_y_mm, 0));
  d.section.forEach((pts, k) => pts.forEach((p, j) => grow(p[0], p[1],
    j ? d.half_width[k][j - 1] : d.half_width[k][0])));
  const padx = 0.05 * (box.x1 - box.x0);
  const pady = 0.05 * (box.y1 - box.y0);
  box.x0 -= padx; box.x1 += padx; box.y0 -= pady; box.y1 += pady;
  const area = { x0: 52, x1: WSIDE - 12, y0: 34, y1: H - 62 };
  const scale = Math.min((area.x1 - area.x0) / (box.x1 - box.x0),
    (area.y1 - area.y0) / (box.y1 - box.y0));
  // equal aspect: the data box grows on the short side, centred
  const cx = (box.x0 + box.x1) / 2;
  const cy = (box.y0 + box.y1) / 2;
  const hw = (area.x1 - area.x0) / scale / 2;
  const hh = (area.y1 - area.y0) / scale / 2;
  const lim = { x0: cx - hw, x1: cx + hw, y0: cy - hh, y1: cy + hh };
  const X = (x) => area.x0 + (x - lim.x0) * scale;
  const Y = (y) => area.y1 - (y - lim.y0) * scale;
  const Q = (p) => [X(p[0]), Y(p[1])];

  let s = `<svg xmlns="http://www.w3.org/2000/svg" width="${WSIDE}" height="${H}" ` +
    `viewBox="0 0 ${WSIDE} ${H}" font-family="${FONT}" class="graspviz-preshape-side">`;
  s += `<defs><clipPath id="gvpsclip${uid}"><rect x="${area.x0}" y="${area.y0}" ` +
    `width="${area.x1 - area.x0}" height="${area.y1 - area.y0}"/></clipPath></defs>`;
  s += text((area.x0 + area.x1) / 2, 18, d.titles[1], { size: 13 });
  s += `<rect x="${area.x0}" y="${area.y0}" width="${area.x1 - area.x0}" ` +
    `height="${area.y1 - area.y0}" fill="white" stroke="#333" stroke-width="0.9"/>`;
  // ticks and grid
  let axes = "";
  for (const t of niceTicks(lim.x0, lim.x1, 7)) {
    axes += `<path d="M${X(t).toFixed(1)},${area.y0}V${area.y1}" stroke="#eee"/>` +
      `<path d="M${X(t).toFixed(1)},${area.y1}v4" stroke="#333"/>` +
      text(X(t), area.y1 + 15, tickText(t), { size: 9.5 });
  }
  for (const t of niceTicks(lim.y0, lim.y1, 7)) {
    axes += `<path d="M${area.x0},${Y(t).toFixed(1)}H${area.x1}" stroke="#eee"/>` +
      `<path d="M${area.x0},${Y(t).toFixed(1)}h-4" stroke="#333"/>` +
      text(area.x0 - 7, Y(t) + 3.5, tickText(t), { size: 9.5, anchor: "end" });
  }
  s += axes;
  s += text((area.x0 + area.x1) / 2, area.y1 + 32, "mm (across the axis, along the palm)",
    { size: 10.5 });
  s += `<g transform="translate(14 ${(area.y0 + area.y1) / 2}) rotate(-90)">` +
    text(0, 0, "mm (palmar)", { size: 10.5 }) + "</g>";
  let g = `<g clip-path="url(#gvpsclip${uid})">`;
  g += `<circle cx="${X(0).toFixed(1)}" cy="${Y(0).toFixed(1)}" r="${(r * scale).toFixed(2)}" ` +
    `fill="${ORANGE}" fill-opacity="0.3"/>`;
  g += `<path d="M${X(d.palm_x_mm[0]).toFixed(1)},${Y(d.palm_y_mm).toFixed(1)}` +
    `H${X(d.palm_x_mm[1]).toFixed(1)}" stroke="${d.colors[0]}" stroke-width="2.2"/>`;
  let atLimit = false;
  let capsules = "";
  let marks = "";
  d.section.forEach((pts, k) => {
    const color = d.colors[k + 1];
    for (let j = 0; j < 3; j++) { // link j from joint j to joint j + 1, half its thickness
      const a = pts[j];
      const b = pts[j + 1];
      const h = d.half_width[k][j];
      const dx = b[0] - a[0];
      const dy = b[1] - a[1];
      const n = Math.max(Math.hypot(dx, dy), 1e-9);
      const nx = (-dy / n) * h;
      const ny = (dx / n) * h;
      const poly = [[a[0] + nx, a[1] + ny], [b[0] + nx, b[1] + ny], [b[0] - nx, b[1] - ny],
        [a[0] - nx, a[1] - ny]].map(Q);
      capsules += `<path d="${pathOf(poly, true)}" fill="${color}" fill-opacity="0.18"/>` +
        `<circle cx="${X(b[0]).toFixed(1)}" cy="${Y(b[1]).toFixed(1)}" ` +
        `r="${(h * scale).toFixed(2)}" fill="${color}" fill-opacity="0.18"/>`;
      if (d.contact[k][j] === 0) {
        atLimit = true;
        marks += `<rect x="${(X(a[0]) - 5).toFixed(1)}" y="${(Y(a[1]) - 5).toFixed(1)}" ` +
          `width="10" height="10" fill="none" stroke="${color}" stroke-width="1.3"/>`;
      }
    }
    const dash = d.wrapped[k] ? "" : ' stroke-dasharray="5,3"';
    marks += `<path d="${pathOf(pts.map(Q))}" stroke="${color}" stroke-width="1.6" ` +
      `fill="none"${dash}/>`;
    for (const p of pts) {
      marks += `<circle cx="${X(p[0]).toFixed(1)}" cy="${Y(p[1]).toFixed(1)}" r="3" ` +
        `fill="${color}"/>`;
    }
    if (!d.wrapped[k]) marks += cross(Q(pts[3]), 10, "red", 2);
  });
  g += capsules + marks + "</g>";
  s += g;
  const entries = [{ label: `object r = ${f1(r)} mm`, patch: ORANGE },
    { label: "palm (centre plane)", line: { color: d.colors[0], width: 2.2 } }]
    .concat(fingerEntries(d));
  if (atLimit) entries.push({ label: "joint at its flexion limit", square: "#555" });
  // the legend goes to the corner of the plot that covers the fewest drawn points
  const [lw, lh] = legendSize(entries);
  const drawn = [];
  d.section.forEach((pts, k) => pts.forEach((p, j) => {
    const h = j ? d.half_width[k][j - 1] : d.half_width[k][0];
    for (const [ox, oy] of [[0, 0], [h, 0], [-h, 0], [0, h], [0, -h]]) {
      drawn.push(Q([p[0] + ox, p[1] + oy]));
    }
    if (j < 3) {
      for (let t = 0.25; t < 1; t += 0.25) {
        drawn.push(Q([p[0] + t * (pts[j + 1][0] - p[0]), p[1] + t * (pts[j + 1][1] - p[1])]));
      }
    }
  }));
  for (let i = 0; i < 24; i++) {
    const th = (2 * Math.PI * i) / 24;
    drawn.push(Q([r * Math.cos(th), r * Math.sin(th)]));
    drawn.push(Q([0.5 * r * Math.cos(th), 0.5 * r * Math.sin(th)]));
  }
  for (let t = 0; t <= 1; t += 0.05) {
    drawn.push(Q([d.palm_x_mm[0] + t * (d.palm_x_mm[1] - d.palm_x_mm[0]), d.palm_y_mm]));
  }
  const spots = [[area.x0 + 5, area.y0 + 5], [area.x1 - 5 - lw, area.y0 + 5],
    [area.x0 + 5, area.y1 - 5 - lh], [area.x1 - 5 - lw, area.y1 - 5 - lh]];
  const covered = ([x, y]) => drawn.filter((p) => p[0] > x - 4 && p[0] < x + lw + 4
    && p[1] > y - 4 && p[1] < y + lh + 4).length;
  const counts = spots.map(covered);
  const best = spots[counts.indexOf(Math.min(...counts))];
  s += legend(best[0], best[1], entries);
  let foot = `Eq. 1 = ${d.objective_mm.toFixed(2)} mm`;
  if (d.other) {
    foot += `; other minimum x = ${f1(d.other.x_mm)} mm, α = ${f1(d.other.alpha_deg)}°, ` +
      `Eq. 1 = ${d.other.objective_mm.toFixed(2)} mm`;
  }
  s += text(WSIDE / 2, H - 6, foot, { size: 9, fill: "#555", italic: true });
  return s + "</svg>";
}

let views = 0;

function render({ model, el }) {
  el.classList.add("graspviz-preshape-view");
  const root = document.createElement("div");
  root.style.display = "flex";
  root.style.flexWrap = "wrap";
  root.style.gap = "4px";
  el.appendChild(root);
  let frame = 0;
  views += 1;
  const uid = `${views}${Math.random().toString(36).slice(2, 7)}`;
  const draw = () => {
    const arrived = performance.now();
    const d = model.get("data") || {};
    const id = d.id === undefined ? "" : String(d.id);
    const has = d.radius_mm !== undefined;
    if (has) {
      try {
        root.innerHTML = panel3d(d, uid) + sideView(d, uid);
      } catch (err) {
        root.innerHTML = `<div class="graspviz-preshape-view-error" style="color:#a00">` +
          `drawing failed: ${esc(err && err.message)}</div>`;
        console.error("graspviz PreshapeView", err);
      }
    } else {
      root.innerHTML = "";
    }
    const built = performance.now();
    if (frame) cancelAnimationFrame(frame);
    frame = requestAnimationFrame(() => {
      frame = 0;
      if (has) el.setAttribute("data-graspviz-radius", String(d.radius_mm));
      else el.removeAttribute("data-graspviz-radius");
      // when the data arrived, the SVG was built, this frame began (performance.now(), ms)
      el.setAttribute("data-graspviz-timing", [arrived, built, performance.now()]
        .map((t) => t.toFixed(1)).concat([String(d.compute_ms ?? "")]).join(","));
      el.setAttribute("data-graspviz-drawn", id);
    });
  };
  model.on("change:data", draw);
  draw();
  return () => {
    model.off("change:data", draw);
    if (frame) cancelAnimationFrame(frame);
  };
}

export default { render };
