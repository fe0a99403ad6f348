// The node panel: label, role, status/existence, observations, the candidate
// parents as a bar chart of posteriors, and their history over frames.
//
// The candidates are stage 3's (docs/method.md): the objects that could own the
// node, plus the null parent, with posterior z, evidence L and decision
// Λ = L + log z. A unit's stored parent may instead be a carrier, chosen by
// stage 4's carrier decision; the panel says which of the two the parent is,
// so a chart whose top bar is "oven" under a parent "control panel" reads right.
import { barChart, lineChart } from './charts.js';
import { SERIES } from './colors.js';
import { statusText } from './node_status.js';

function parentName(brief, id) {
  if (id === null) return 'no parent';
  return brief ? `${brief.label} #${id}` : `#${id}`;
}

// detail: /api/nodes/{id}
export function renderDetail(detail) {
  const n = detail.node;
  document.getElementById('detail-empty').classList.add('hidden');
  const box = document.getElementById('detail');
  box.classList.remove('hidden');
  box.dataset.nodeId = n.id;
  document.getElementById('detail-title').textContent = `${n.label} #${n.id}`;

  const fields = [
    ['label', n.label],
    ['role', n.role],
    ['status', statusText(n)],
    ['external id', n.external_id || '—'],
    ['score', n.score.toFixed(3)],
    ['observations', `${n.observation_count}` + (n.first_frame >= 0 ? ` (frames ${n.first_frame}–${n.last_frame})` : '')],
    ['points', `${n.point_count}`],
  ];
  const dl = document.getElementById('detail-fields');
  dl.replaceChildren();
  for (const [k, v] of fields) {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    dd.dataset.field = k;
    dl.append(dt, dd);
  }

  // One colour per candidate parent, shared by the bars and the history lines.
  const order = [...detail.candidates].sort((a, b) => b.probability - a.probability);
  const winner = bestDecision(detail.candidates);
  const colourOf = new Map(order.map((c, i) => [String(c.parent), SERIES[i % SERIES.length]]));
  barChart(document.getElementById('candidates-chart'), order.map((c) => ({
    key: String(c.parent), label: parentName(c.node, c.parent), value: c.probability,
    colour: colourOf.get(String(c.parent)), chosen: winner !== null && c.parent === winner.parent,
    title: `z = ${c.probability.toFixed(3)}, L = ${c.log_odds.toFixed(2)}, Λ = ${c.decision.toFixed(2)}, ` +
      `seen together in ${c.observations} frames`,
  })));
  document.getElementById('carrier-decision').textContent = decisionText(n, detail.parents, winner);

  const series = new Map();
  for (const h of detail.history) {
    const key = String(h.parent);
    if (!series.has(key)) {
      series.set(key, { key, label: parentName(h.node, h.parent), colour: colourOf.get(key) || '#888', points: [] });
    }
    series.get(key).points.push([h.frame, h.probability]);
  }
  for (const s of series.values()) s.points.sort((a, b) => a[0] - b[0]);
  lineChart(document.getElementById('history-chart'), [...series.values()]);

  const links = document.getElementById('detail-links');
  links.replaceChildren();
  const item = (text, id) => {
    const li = document.createElement('li');
    li.textContent = text;
    li.dataset.nodeId = id;
    links.append(li);
  };
  for (const e of detail.parents)
    item(`parent ${parentName(e.node, e.parent)} (${e.kind}, p=${e.posterior.toFixed(2)})${e.relation ? ': ' + e.relation : ''}`, e.parent);
  for (const e of detail.children)
    item(`child ${parentName(e.node, e.child)} (${e.kind}, p=${e.posterior.toFixed(2)})`, e.child);
  if (detail.parents.length + detail.children.length === 0) item('no edges', '');
}

// The candidate with the highest decision score Λ: stage 3's choice.
export function bestDecision(candidates) {
  let best = null;
  for (const c of candidates) if (best === null || c.decision > best.decision) best = c;
  return best;
}

// What the stored parent is, beside the chart: stage 3's winner itself, or a
// carrier stage 4 put between the unit and that object.
export function decisionText(node, parents, winner) {
  const part = parents.find((e) => e.kind === 'part');
  const chose = winner === null ? 'no candidates are stored'
    : `stage 3 chose ${parentName(winner.node, winner.parent)} (highest Λ = ${winner.decision.toFixed(2)})`;
  if (!part) return `Parent: none stored; ${chose}.`;
  const parent = `${parentName(part.node, part.parent)}${part.node ? ` (${part.node.role})` : ''}`;
  if (winner !== null && part.parent === winner.parent) return `Parent: ${parent}, the candidate with the highest Λ.`;
  if (node.role === 'unit' && part.node && part.node.role === 'carrier')
    return `Parent: ${parent}, by the carrier decision (stage 4: the carrier that best fits the unit, by the ` +
      `map's prior and 3D proximity); ${chose} at the object level.`;
  return `Parent: ${parent}; ${chose}.`;
}

export function clearDetail() {
  document.getElementById('detail-empty').classList.remove('hidden');
  const box = document.getElementById('detail');
  box.classList.add('hidden');
  delete box.dataset.nodeId;
}
