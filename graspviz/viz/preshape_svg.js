// graspviz PreshapeView: SVG helpers shared by its two panels (concatenated before
// preshape_3d.js and preshape_view.js into one anywidget ESM by preshape_view.py).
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
