// Small SVG charts for the node panel: candidate posteriors as bars, and their
// history over frames as lines. Plain SVG keeps them inspectable (and testable).
const NS = 'http://www.w3.org/2000/svg';

function el(tag, attrs = {}, text = null) {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== null) e.textContent = text;
  return e;
}

// bars: [{key, label, value (0..1), colour, chosen, title (tooltip)}]
export function barChart(container, bars, { width = 340, barHeight = 16, labelWidth = 150 } = {}) {
  container.replaceChildren();
  if (bars.length === 0) {
    container.textContent = 'no candidate parents stored';
    return;
  }
  const svg = el('svg', { width, height: bars.length * (barHeight + 4) + 4, class: 'bar-chart' });
  const plot = width - labelWidth - 44;
  bars.forEach((b, i) => {
    const y = 2 + i * (barHeight + 4);
    svg.append(el('text', { x: 0, y: y + barHeight - 4 }, b.label));
    const rect = el('rect', {
      x: labelWidth, y, height: barHeight, width: Math.max(1, b.value * plot), fill: b.colour,
      class: b.chosen ? 'bar chosen' : 'bar', 'data-parent': b.key, 'data-probability': b.value,
    });
    if (b.title) rect.append(el('title', {}, b.title));
    svg.append(rect);
    svg.append(el('text', { x: labelWidth + Math.max(1, b.value * plot) + 4, y: y + barHeight - 4 }, b.value.toFixed(3)));
  });
  container.append(svg);
}

// series: [{key, label, colour, points: [[frame, value]]}], value in 0..1
export function lineChart(container, series, { width = 340, height = 150 } = {}) {
  container.replaceChildren();
  const all = series.flatMap((s) => s.points);
  if (all.length === 0) {
    container.textContent = 'no history stored';
    return;
  }
  const frames = all.map((p) => p[0]);
  const f0 = Math.min(...frames), f1 = Math.max(...frames);
  const left = 30, right = 8, top = 6, bottom = 20;
  const x = (f) => left + (f1 === f0 ? 0.5 : (f - f0) / (f1 - f0)) * (width - left - right);
  const y = (v) => top + (1 - v) * (height - top - bottom);
  const svg = el('svg', { width, height, class: 'line-chart' });
  svg.append(el('line', { x1: left, y1: y(0), x2: width - right, y2: y(0), class: 'axis' }));
  svg.append(el('line', { x1: left, y1: y(0), x2: left, y2: y(1), class: 'axis' }));
  svg.append(el('text', { x: 2, y: y(1) + 8 }, '1'));
  svg.append(el('text', { x: 2, y: y(0) }, '0'));
  svg.append(el('text', { x: left, y: height - 4 }, `frame ${f0}`));
  svg.append(el('text', { x: width - right - 60, y: height - 4 }, `frame ${f1}`));
  for (const s of series) {
    const pts = s.points.map(([f, v]) => `${x(f).toFixed(1)},${y(v).toFixed(1)}`).join(' ');
    svg.append(el('polyline', { points: pts, fill: 'none', stroke: s.colour, 'stroke-width': 2, class: 'series', 'data-parent': s.key }));
    if (s.points.length === 1) svg.append(el('circle', { cx: x(s.points[0][0]), cy: y(s.points[0][1]), r: 3, fill: s.colour }));
  }
  container.append(svg);
}
