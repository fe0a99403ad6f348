// The query box and the rows list: caret errors inline, answers and their
// chains as a highlight for the 3D view, one list item per row.
import { edgeKey } from './scene_view.js';

// Rows come from /api/query (the query library's JSON, as `fsg query --json`).
// A step's edge: {posterior, kind, arrow}; "<-" means the step is the child of the next one.
function stepEdge(path, i) {
  const s = path[i], next = path[i + 1];
  if (!s.edge || !next) return null;
  return s.edge.arrow === '->' ? { child: next.id, parent: s.id, ...s.edge } : { child: s.id, parent: next.id, ...s.edge };
}

export function highlightOf(rows) {
  const answers = new Set(), chain = new Set(), edges = new Set();
  for (const row of rows) {
    answers.add(row.id);
    (row.path || []).forEach((s, i) => {
      if (s.id !== row.id) chain.add(s.id);
      const e = stepEdge(row.path, i);
      if (e) edges.add(edgeKey(e.child, e.parent));
    });
  }
  return { answers, chain, edges };
}

export function chainText(row) {
  const path = row.path || [];
  return path.map((s, i) => {
    const name = `${s.label} #${s.id}`;
    if (!s.edge || i === path.length - 1) return name;
    const remote = s.edge.kind === 'remote' ? '[remote]' : '';
    return `${name} ${s.edge.arrow}${remote}${Number(s.edge.posterior).toFixed(2)}`;
  }).join(' ');
}

// The relation text of a row: the query library's own field when it has one
// (issue 11), else the stored relation of the row's first edge on its chain.
export function relationText(row, edgesByKey) {
  if (typeof row.relation === 'string' && row.relation) return row.relation;
  const path = row.path || [];
  for (let i = 0; i + 1 < path.length; i++) {
    const e = stepEdge(path, i);
    if (!e) continue;
    if (typeof e.relation === 'string' && e.relation) return e.relation;
    const stored = edgesByKey.get(edgeKey(e.child, e.parent));
    if (stored && stored.relation) return stored.relation;
  }
  return '';
}

export function renderRows(result, edgesByKey, onPick) {
  const list = document.getElementById('rows');
  list.replaceChildren();
  const rows = result ? result.rows : [];
  const cut = result && rows.length < result.count ? `, first ${rows.length} shown` : '';
  document.getElementById('rows-count').textContent = result ? `(${result.count}${cut})` : '';
  document.getElementById('rows-note').textContent = result && result.note ? result.note : '';
  // explain / show / path answer with text (the plan, the node, the path).
  const text = document.getElementById('rows-text');
  text.textContent = result && result.text ? result.text : '';
  text.classList.toggle('hidden', !(result && result.text));
  for (const row of rows) {
    const li = document.createElement('li');
    li.dataset.nodeId = row.id;
    const head = document.createElement('div');
    head.className = 'row-head';
    const label = document.createElement('span');
    label.className = 'row-label';
    label.textContent = `${row.label} #${row.id}`;
    const prob = document.createElement('span');
    prob.className = 'row-prob';
    prob.textContent = `p = ${Number(row.probability ?? row.confidence).toFixed(3)}`;
    head.append(label, prob);
    // Not a clear decision: a marker, the reason, and the alternatives.
    if (row.reason) {
      const mark = document.createElement('span');
      mark.className = 'row-uncertain';
      mark.textContent = '?';
      mark.title = row.reason;
      head.append(mark);
    }
    li.append(head);
    if (row.reason) li.append(noteLine('row-reason', `uncertain: ${row.reason}`));
    for (const alt of row.alternatives || [])
      li.append(noteLine('row-alternative', `alternative (${alt.kind}) p = ${Number(alt.probability).toFixed(3)}: ${chainText(alt)}`));
    const relation = relationText(row, edgesByKey);
    if (relation) {
      const r = document.createElement('div');
      r.className = 'row-relation';
      r.textContent = relation;
      li.append(r);
    }
    if ((row.path || []).length > 1) {
      const c = document.createElement('div');
      c.className = 'row-chain';
      c.textContent = chainText(row);
      li.append(c);
    }
    li.addEventListener('click', () => onPick(row.id));
    list.append(li);
  }
  // An empty or short answer: the chains just below the cut, with why they missed.
  for (const miss of (result && result.near_misses) || []) {
    const li = document.createElement('li');
    li.className = 'near-miss';
    li.dataset.nodeId = miss.id;
    li.append(noteLine('row-head', `near miss: ${miss.label} #${miss.id}  p = ${Number(miss.probability).toFixed(3)}`));
    li.append(noteLine('row-reason', miss.reason));
    if ((miss.path || []).length > 1) li.append(noteLine('row-chain', chainText(miss)));
    li.addEventListener('click', () => onPick(miss.id));
    list.append(li);
  }
}

function noteLine(className, text) {
  const d = document.createElement('div');
  d.className = className;
  d.textContent = text;
  return d;
}

// body: the 400 reply of /api/query ({error, message, line, column, length}).
// moveCaret: put the text cursor on the error (only right after the user ran
// the query: a re-run after a commit must not move the cursor of someone typing).
export function showQueryError(body, moveCaret) {
  const pre = document.getElementById('query-error');
  const input = document.getElementById('query-input');
  pre.textContent = body.error;
  pre.dataset.line = body.line ?? '';
  pre.dataset.column = body.column ?? '';
  pre.classList.remove('hidden');
  input.setAttribute('aria-invalid', 'true');
  // Put the text cursor on the offending token (single-line box: line 1 only).
  if (moveCaret && body.line === 1 && body.column) {
    // Columns count code points; the input's offsets count UTF-16 units.
    const cps = [...input.value];
    const start = cps.slice(0, body.column - 1).join('').length;
    const end = cps.slice(0, body.column - 1 + (body.length || 1)).join('').length;
    input.setSelectionRange(start, end);
  }
}

export function clearQueryError() {
  document.getElementById('query-error').classList.add('hidden');
  document.getElementById('query-input').removeAttribute('aria-invalid');
}
