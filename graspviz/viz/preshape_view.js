// graspviz PreshapeView front end (anywidget ESM): lesson 02's explorer drawn as SVG.
//
// The `data` trait holds one result of the planar preshape model (graspviz.viz.preshape_view
// .view_data: lengths in mm, angles in degrees) and an update id. Two panels, as in the
// static matplotlib figure: the paper's Figure 3/4 in 3-D (a fixed parallel projection) and
// the wrap seen along the axis. After drawing, in the animation frame that paints it, the
// view writes the id into data-graspviz-drawn (the radius drawn into data-graspviz-radius,
// and when the data arrived, the SVG was built and the frame began into
// data-graspviz-timing); an update without a result clears the drawing.

const FONT = "DejaVu Sans, Verdana, Arial, sans-serif";
const ORANGE = "#ffa500";
const W3D = 470;
const WSIDE = 470;
const H = 430;

function esc(s) {
  return String(s).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;")
    .replace(/"/g, "&quot;");
}

function f1(v) {
  return (Math.round(v * 10) / 10).toFixed(1);
}

function niceTicks(lo, hi, target) {
  const span = hi - lo;
  if (!(span > 0)) return [lo];
  const raw = span / target;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  const step = (m < 1.5 ? 1 : m < 3 ? 2 : m < 7 ? 5 : 10) * p;
  const out = [];
  for (let t = Math.ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) {
    out.push(Math.abs(t) < 1e-9 * step ? 0 : t);
  }
  return out;
}

function tickText(t) {
  return String(Math.round(t * 1000) / 1000).replace("-", "\u2212");
}

function text(x, y, s, opts = {}) {
  const size = opts.size || 11;
  const anchor = opts.anchor || "middle";
  const weight = opts.weight ? ` font-weight="${opts.weight}"` : "";
  const fill = opts.fill ? ` fill="${opts.fill}"` : "";
  const base = opts.base ? ` dominant-baseline="${opts.base}"` : "";
  const style = opts.italic ? ' font-style="italic"' : "";
  return `<text x="${x.toFixed(1)}" y="${y.toFixed(1)}" font-size="${size}" ` +
    `text-anchor="${anchor}"${weight}${fill}${base}${style}>${esc(s)}</text>`;
}

function pathOf(pts, close) {
  return pts.map((p, i) => `${i ? "L" : "M"}${p[0].toFixed(1)},${p[1].toFixed(1)}`).join("") +
    (close ? "Z" : "");
}

function cross(p, size, color, width) {
  const [x, y] = p;
  const s = size / 2;
  return `<path d="M${x - s},${y - s}L${x + s},${y + s}M${x - s},${y + s}L${x + s},${y - s}" ` +
    `stroke="${color}" stroke-width="${width}" fill="none"/>`;
}

// A legend box: entries [{label, line?: {color, dash}, dot?: color, patch?: color,
// square?: color}], drawn at (x, y) (top left).
function legendSize(entries) {
  return [8 + 26 + Math.max(...entries.map((e) => e.label.length)) * 5.4 + 4,
    entries.length * 14 + 6];
}

function legend(x, y, entries) {
  const rowH = 14;
  const width = legendSize(entries)[0];
  let s = `<g font-family="${FONT}"><rect x="${x}" y="${y}" width="${width.toFixed(0)}" ` +
    `height="${entries.length * rowH + 6}" rx="3" fill="white" fill-opacity="0.85" ` +
    `stroke="#ccc"/>`;
  entries.forEach((e, i) => {
    const cy = y + 10 + i * rowH;
    const cx = x + 8;
    if (e.patch) {
      s += `<rect x="${cx}" y="${cy - 4}" width="20" height="8" fill="${e.patch}" ` +
        `fill-opacity="0.35"/>`;
    }
    if (e.line) {
      const dash = e.line.dash ? ' stroke-dasharray="4,2"' : "";
      s += `<line x1="${cx}" y1="${cy}" x2="${cx + 20}" y2="${cy}" stroke="${e.line.color}" ` +
        `stroke-width="${e.line.width || 1.5}"${dash}/>`;
    }
    if (e.dot) s += `<circle cx="${cx + 10}" cy="${cy}" r="${e.r || 3.2}" fill="${e.dot}"/>`;
    if (e.square) {
      s += `<rect x="${cx + 6}" y="${cy - 4}" width="8" height="8" fill="none" ` +
        `stroke="${e.square}" stroke-width="1.2"/>`;
    }
    s += text(cx + 26, cy + 3.5, e.label, { size: 9.5, anchor: "start" });
  });
  return s + "</g>";
}

function fingerEntries(d) {
  return d.fingers.map((f, k) => ({
    label: d.labels[k], dot: d.colors[k + 1], line: { color: d.colors[k + 1], dash: !d.wrapped[k] },
  }));
}

// -- 3-D panel: parallel projection from (azimuth, elevation) ------------------------------
const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub3 = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add3 = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const mul3 = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const cross3 = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0]];
const unit3 = (a) => mul3(a, 1 / Math.hypot(a[0], a[1], a[2]));

function convexHull(pts) {
  const p = pts.slice().sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const turn = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower = [];
  for (const q of p) {
    while (lower.length >= 2 && turn(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) {
      lower.pop();
    }
    lower.push(q);
  }
  const upper = [];
  for (let i = p.length - 1; i >= 0; i--) {
    const q = p[i];
    while (upper.length >= 2 && turn(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) {
      upper.pop();
    }
    upper.push(q);
  }
  return lower.slice(0, -1).concat(upper.slice(0, -1));
}

function panel3d(d, uid) {
  const az = (d.view[0] * Math.PI) / 180;
  const el = (d.view[1] * Math.PI) / 180;
  const R = [-Math.sin(az), Math.cos(az), 0];
  const U = [-Math.sin(el) * Math.cos(az), -Math.sin(el) * Math.sin(az), Math.cos(el)];
  const D = [Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el)];
  // the cube around the hand, as the static figure's equal axes (hand points, +10 mm)
  const all = [d.cmc].concat(...d.joints);
  const lo = [0, 1, 2].map((i) => Math.min(...all.map((p) => p[i])));
  const hi = [0, 1, 2].map((i) => Math.max(...all.map((p) => p[i])));
  const centre = [0, 1, 2].map((i) => (lo[i] + hi[i]) / 2);
  const half = Math.max(...[0, 1, 2].map((i) => hi[i] - lo[i])) / 2 + 10;
  const blo = centre.map((c) => c - half);
  const bhi = centre.map((c) => c + half);
  const corner = (ix, iy, iz) => [ix ? bhi[0] : blo[0], iy ? bhi[1] : blo[1],
    iz ? bhi[2] : blo[2]];
  // screen placement: fit the projected cube into the plot area
  const area = { x0: 62, x1: W3D - 40, y0: 44, y1: H - 58 };
  const corners = [];
  for (let c = 0; c < 8; c++) corners.push(corner(c & 1, (c >> 1) & 1, (c >> 2) & 1));
  const sx = corners.map((p) => dot3(p, R));
  const sy = corners.map((p) => -dot3(p, U));
  const [mx0, mx1, my0, my1] = [Math.min(...sx), Math.max(...sx), Math.min(...sy),
    Math.max(...sy)];
  const scale = Math.min((area.x1 - area.x0) / (mx1 - mx0), (area.y1 - area.y0) / (my1 - my0));
  const ox = (area.x0 + area.x1) / 2 - (scale * (mx0 + mx1)) / 2;
  const oy = (area.y0 + area.y1) / 2 - (scale * (my0 + my1)) / 2;
  const P = (p) => [ox + scale * dot3(p, R), oy - scale * dot3(p, U)];
  const mid = P(centre);

  let s = `<svg xmlns="http://www.w3.org/2000/svg" width="${W3D}" height="${H}" ` +
    `viewBox="0 0 ${W3D} ${H}" font-family="${FONT}" class="graspviz-preshape-3d">`;
  s += `<defs><clipPath id="gvp3clip${uid}"><rect x="4" y="30" width="${W3D - 8}" ` +
    `height="${H - 62}"/></clipPath></defs>`;
  s += text(W3D / 2, 18, d.titles[0], { size: 13 });
  // back panes (away from the eye) with grid lines at the ticks
  const ticks = [0, 1, 2].map((i) => niceTicks(blo[i], bhi[i], 7));
  const back = [0, 1, 2].map((i) => (D[i] > 0 ? blo[i] : bhi[i]));
  const front = [0, 1, 2].map((i) => (D[i] > 0 ? bhi[i] : blo[i]));
  let grid = "";
  for (let i = 0; i < 3; i++) {
    const [j, k] = [0, 1, 2].filter((a) => a !== i);
    const pane = [[blo[j], blo[k]], [bhi[j], blo[k]], [bhi[j], bhi[k]], [blo[j], bhi[k]]]
      .map(([a, b]) => { const p = [0, 0, 0]; p[i] = back[i]; p[j] = a; p[k] = b; return P(p); });
    s += `<path d="${pathOf(pane, true)}" fill="#f2f2f2" stroke="#bbb" stroke-width="0.8"/>`;
    for (const [a, b] of [[j, k], [k, j]]) {
      for (const t of ticks[a]) {
        const p = [0, 0, 0];
        const q = [0, 0, 0];
        p[i] = q[i] = back[i];
        p[a] = q[a] = t;
        p[b] = blo[b];
        q[b] = bhi[b];
        grid += `<path d="${pathOf([P(p), P(q)])}"/>`;
      }
    }
  }
  s += `<g stroke="#dcdcdc" stroke-width="0.8">${grid}</g>`;
  // tick labels: x and y along the front floor edges, z along the rightmost vertical edge
  const floor = back[2];
  const zEdge = [0, 1].map((i) => (R[i] > 0 ? bhi[i] : blo[i]));
  const edges = [
    { axis: 0, at: (t) => [t, front[1], floor], label: "x (mm)" },
    { axis: 1, at: (t) => [front[0], t, floor], label: "y (mm)" },
    { axis: 2, at: (t) => [zEdge[0], zEdge[1], t], label: "z (mm)" },
  ];
  for (const e of edges) {
    const a = P(e.at(blo[e.axis]));
    const b = P(e.at(bhi[e.axis]));
    const m = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
    let out = [m[0] - mid[0], m[1] - mid[1]];
    const n = Math.hypot(out[0], out[1]) || 1;
    out = [out[0] / n, out[1] / n];
    s += `<path d="${pathOf([a, b])}" stroke="#555" stroke-width="0.9"/>`;
    for (const t of ticks[e.axis]) {
      const p = P(e.at(t));
      s += `<path d="${pathOf([p, [p[0] + 4 * out[0], p[1] + 4 * out[1]]])}" stroke="#555"/>`;
      s += text(p[0] + 15 * out[0], p[1] + 15 * out[1] + 3.5, tickText(t), { size: 9.5 });
    }
    const off = e.axis === 2 ? 50 : 40;
    s += text(m[0] + off * out[0], m[1] + off * out[1] + 4, e.label, { size: 10.5 });
  }
  // depth of a point in front of (>0) or behind (<0) the cylinder's axis, along the view
  const e = unit3(d.axis_direction);
  const a0 = d.axis_point;
  const depth = (p) => {
    const rel = sub3(p, a0);
    return dot3(sub3(rel, mul3(e, dot3(rel, e))), D);
  };
  const items = []; // {z, svg}
  d.joints.forEach((pts, k) => {
    const color = d.colors[k + 1];
    const chain = [d.cmc].concat(pts);
    const dash = d.wrapped[k] ? "" : ' stroke-dasharray="5,3"';
    for (let j = 0; j + 1 < chain.length; j++) {
      const m = mul3(add3(chain[j], chain[j + 1]), 0.5);
      items.push({ z: depth(m), svg: `<path d="${pathOf([P(chain[j]), P(chain[j + 1])])}" ` +
        `stroke="${color}" stroke-width="1.6" fill="none"${dash}/>` });
    }
    for (let j = 0; j < 3; j++) {
      const q = P(pts[j]);
      items.push({ z: depth(pts[j]) + 0.01, svg: `<circle cx="${q[0].toFixed(1)}" ` +
        `cy="${q[1].toFixed(1)}" r="3.6" fill="${color}" stroke="white" stroke-width="0.6"/>` });
    }
    if (!d.wrapped[k]) items.push({ z: depth(pts[3]) + 0.02, svg: cross(P(pts[3]), 9, "red", 2) });
  });
  const c = P(d.cmc);
  items.push({ z: depth(d.cmc) + 0.01, svg: `<circle cx="${c[0].toFixed(1)}" ` +
    `cy="${c[1].toFixed(1)}" r="5" fill="${d.colors[0]}" stroke="white" stroke-width="0.6"/>` });
  items.sort((p, q) => p.z - q.z);
  // the cylinder: projected outline (convex hull of both rims) and its two rims
  let u = cross3(e, [0, 0, 1]);
  if (Math.hypot(...u) < 1e-9) u = cross3(e, [1, 0, 0]);
  u = unit3(u);
  const v = cross3(e, u);
  const rims = [-1, 1].map((sgn) => {
    const cen = add3(a0, mul3(e, sgn * d.half_length_mm));
    const out = [];
    for (let i = 0; i < 48; i++) {
      const th = (2 * Math.PI * i) / 48;
      out.push(P(add3(cen, add3(mul3(u, d.radius_mm * Math.cos(th)),
        mul3(v, d.radius_mm * Math.sin(th))))));
    }
    return out;
  });
  const hull = convexHull(rims[0].concat(rims[1]));
  let cyl = `<path d="${pathOf(hull, true)}" fill="${ORANGE}" fill-opacity="0.28" ` +
    `stroke="#c98000" stroke-width="0.9"/>`;
  for (const rim of rims) {
    cyl += `<path d="${pathOf(rim, true)}" fill="none" stroke="#c98000" stroke-width="0.7" ` +
      `stroke-opacity="0.8"/>`;
  }
  const axisEnds = [-1, 1].map((sgn) => P(add3(a0, mul3(e, sgn * d.half_length_mm))));
  cyl += `<path d="${pathOf(axisEnds)}" stroke="#c98000" stroke-width="0.7" ` +
    `stroke-dasharray="6,3,1,3"/>`;
  s += `<g clip-path="url(#gvp3clip${uid})">`;
  s += items.filter((it) => it.z < 0).map((it) => it.svg).join("");
  s += cyl;
  s += items.filter((it) => it.z >= 0).map((it) => it.svg).join("");
  s += "</g>";
  s += legend(8, 30, [{ label: "CMC", dot: d.colors[0], r: 4.2 }].concat(fingerEntries(d))
    .concat([{ label: `object r = ${f1(d.radius_mm)} mm`, patch: ORANGE }]));
  s += text(W3D / 2, H - 6, `parallel projection from azimuth ${d.view[0]}°, elevation ` +
    `${d.view[1]}°: lengths along the view are foreshortened`,
  { size: 9, fill: "#555", italic: true });
  return s + "</svg>";
}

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
      el.setAttribute("data-graspviz-timing",
        [arrived, built, performance.now()].map((t) => t.toFixed(1)).join(","));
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
