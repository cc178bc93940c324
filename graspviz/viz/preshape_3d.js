// graspviz PreshapeView: the paper's Figure 3/4 as a fixed parallel projection (uses the
// helpers of preshape_svg.js; concatenated before preshape_view.js by preshape_view.py).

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
