// The viewer page: loads the scene, keeps it current while an ingest commits
// (polling /api/version), runs queries, asks where to look next ("Look") and
// shows node details.
// window.fsgViewer exposes the state for the browser test (tests/web/browser).
import { api, ApiError } from './api.js';
import { applyRoleColours } from './colors.js';
import { clearDetail, renderDetail } from './detail_panel.js';
import { renderLook } from './look_panel.js';
import { clearQueryError, highlightOf, renderRows, showQueryError } from './query_panel.js';
import { edgeKey, SceneView } from './scene_view.js';

const MAX_CAMERAS = 40;  // observing cameras drawn for a selected node
const MAX_ROWS = 1000;   // rows listed and highlighted (the count is always the full one)

const state = {
  config: null,
  version: null,
  scenes: [],
  sceneId: null,
  graph: null,
  edgesByKey: new Map(),
  query: '',
  result: null,
  highlighted: [],   // answer node ids of the current query
  look: null,        // /api/look's answer for the current query, while shown
  lookRuns: 0,
  selected: null,
  refreshes: [],     // one entry per refresh: {version, nodes, edges, frame}
  queryRuns: 0,
  busy: 0,
  lastError: null,
};
let view = null;
const $ = (id) => document.getElementById(id);

function setStatus(text, live = false) {
  $('status').textContent = text;
  $('status').classList.toggle('live', live);
}

function message(text) {
  $('view-message').textContent = text || '';
  $('view-message').classList.toggle('hidden', !text);
}

// Every change of what is shown (refresh, query, selection) runs one at a time,
// in order: a refresh started by the poll can never draw an older scene over a
// newer one. state.busy counts the tasks queued or running.
let queue = Promise.resolve();
function serial(fn) {
  state.busy++;
  const run = queue.then(fn).finally(() => { state.busy--; });
  queue = run.catch(() => {});
  return run;
}

// A user action: its failure is shown in the status line, not lost.
function act(fn) {
  serial(fn).catch((e) => {
    state.lastError = String(e.message || e);
    setStatus(`error: ${state.lastError}`);
  });
}

function populateScenes() {
  const select = $('scene-select');
  const current = select.value;
  select.replaceChildren(...state.scenes.map((s) => new Option(`${s.name} (${s.nodes} nodes: ${s.active} active, ${s.tentative} tentative, ${s.retired} retired)`, String(s.id))));
  select.value = state.sceneId !== null ? String(state.sceneId) : current;
}

// Reloads everything shown from the database (after a commit, or a scene change).
async function refresh() {
  state.scenes = (await api.scenes()).scenes;
  if (state.sceneId === null || !state.scenes.some((s) => s.id === state.sceneId))
    state.sceneId = state.config.default_scene ?? (state.scenes[0] ? state.scenes[0].id : null);
  populateScenes();
  if (state.sceneId === null) {
    message('No scene in this database yet; waiting for an ingest to commit.');
    setStatus('waiting for data', true);
    return;
  }
  const graph = await api.graph(state.sceneId);
  const points = await api.points(state.sceneId, state.config.max_points);
  message(graph.nodes.length === 0 ? 'This scene has no nodes yet.' : '');
  state.graph = graph;
  state.edgesByKey = new Map(graph.edges.map((e) => [edgeKey(e.child, e.parent), e]));
  view.setGraph(graph);
  view.setPoints(points);
  if (state.query) await runQuery(state.query);
  if (state.look && !state.look.message) await runLook(state.query);  // where to look may have changed too
  if (state.selected !== null) await select(state.selected);
  state.refreshes.push({ version: graph.version, nodes: graph.nodes.length, edges: graph.edges.length,
    frame: graph.last_committed_frame });
  const frame = graph.last_committed_frame !== null ? ` · frame ${graph.last_committed_frame}` : '';
  setStatus(`${graph.scene.name}: ${graph.nodes.length} nodes, ${graph.edges.length} edges${frame} · live`, true);
}

async function poll() {
  try {
    const v = await api.version();
    if (v.version !== state.version) {
      await serial(refresh);
      state.version = v.version;
    }
  } catch (e) {
    state.lastError = String(e.message || e);
    setStatus(e instanceof ApiError ? `the server says: ${state.lastError}; retrying`
      : `cannot reach the server (${state.lastError}); retrying`);
  } finally {
    setTimeout(poll, state.config.poll_ms);
  }
}

// fromUser: the user ran it (rather than a refresh re-running it after a commit).
// A new query drops the old selection, its frusta and the Look answer: they
// belonged to the last answer.
async function runQuery(text, fromUser = false) {
  state.query = text;
  if (fromUser) clearLook();
  if (fromUser && state.selected !== null) await select(null);
  try {
    const result = await api.query(text, state.sceneId, MAX_ROWS, $('query-tentative').checked, $('query-min-p').value);
    clearQueryError();
    const scene = state.scenes.find((s) => s.name === result.scene);
    if (scene && scene.id !== state.sceneId) {  // `in scene "..."` named another scene
      state.sceneId = scene.id;
      await refresh();
      return;
    }
    state.result = result;
  } catch (e) {
    if (!(e instanceof ApiError) || e.status !== 400) throw e;
    showQueryError(e.body, fromUser);
    state.result = null;
  } finally {
    state.queryRuns++;
  }
  const rows = state.result ? state.result.rows : [];
  renderRows(state.result, state.edgesByKey, (id) => act(() => select(id)));
  const h = highlightOf(rows);
  state.highlighted = [...h.answers];
  view.setHighlight(h);
}

// "Look" (Shift+Enter): `fsg look` for the query box's text. The query runs
// first when it is not the one shown, so the rows and the Look answer agree.
async function runLook(text, fromUser = false) {
  try {
    if (!text.trim()) {
      showLook({ message: 'Type a query first: Look says which nodes of its answer are undecided and where to look.' });
      return;
    }
    if (fromUser && (text !== state.query || !state.result)) await runQuery(text, true);
    if (!state.result) return;  // refused: the query box shows why
    let look = null;
    try {
      look = await api.look(text, state.sceneId, $('query-tentative').checked, $('query-min-p').value);
    } catch (e) {
      if (!(e instanceof ApiError) || e.status !== 400) throw e;
      showQueryError(e.body, fromUser);  // e.g. a count, which has no nodes to look at
    }
    showLook(look);
  } finally {
    state.lookRuns++;
  }
}

// "Go to view" and "Back" in the Look panel: the 3D view's camera.
const lookCamera = {
  atPose: () => view.atPose(),
  go: (pose) => view.goToPose(pose),
  back: () => view.leavePose(),
};

function showLook(look) {
  state.look = look;
  if (!look || !look.view) view.forgetPose();  // no pose to be at any more; the camera stays
  renderLook(look, (id) => act(() => select(id)), lookCamera);
  view.setLook(look && look.targets ? look : null);
}

function clearLook() {
  if (state.look) showLook(null);
}

function clearQuery() {
  clearLook();
  state.query = '';
  state.result = null;
  state.highlighted = [];
  $('query-input').value = '';
  clearQueryError();
  renderRows(null, state.edgesByKey, () => {});
  view.setHighlight(highlightOf([]));
}

// Every k-th observation, so a node seen in hundreds of frames stays readable.
function sample(list, max) {
  if (list.length <= max) return list;
  const step = list.length / max;
  return Array.from({ length: max }, (_, i) => list[Math.floor(i * step)]);
}

async function select(id) {
  if (id === null) {
    state.selected = null;
    clearDetail();
    view.showCameras([]);
    view.setSelected(null);
    markSelectedRow();
    return;
  }
  try {
    const detail = await api.node(id);
    state.selected = id;
    renderDetail(detail);
    view.showCameras(sample(detail.observations, MAX_CAMERAS));
    view.setSelected(id);
  } catch (e) {
    if (!(e instanceof ApiError) || e.status !== 404) throw e;
    await select(null);  // the node is gone (a newer commit replaced it)
  }
  markSelectedRow();
}

function markSelectedRow() {
  for (const li of $('rows').children) li.classList.toggle('selected', Number(li.dataset.nodeId) === state.selected);
}

function wire() {
  $('query-form').addEventListener('submit', (ev) => {
    ev.preventDefault();
    const text = $('query-input').value;
    if (text.trim()) act(() => runQuery(text, true));
    else clearQuery();
  });
  $('query-clear').addEventListener('click', clearQuery);
  // Look: the button, or Shift+Enter in the query box (Enter runs the query).
  $('query-look').addEventListener('click', () => act(() => runLook($('query-input').value, true)));
  $('query-input').addEventListener('keydown', (ev) => {
    if (ev.key !== 'Enter' || !ev.shiftKey) return;
    ev.preventDefault();  // not the form's submit
    act(() => runLook($('query-input').value, true));
  });
  // "include tentative": the current query again, with or without tentative nodes.
  $('query-tentative').addEventListener('change', () => {
    if (state.query) act(() => runQuery(state.query, true));
  });
  // "min p": the current query again with the new edge cut.
  $('query-min-p').addEventListener('change', () => {
    if (state.query) act(() => runQuery(state.query, true));
  });
  // Another scene: the old answers and the selected node belong to the old one.
  $('scene-select').addEventListener('change', (ev) => {
    state.sceneId = Number(ev.target.value);
    clearQuery();  // and its Look answer
    act(async () => {
      await select(null);
      await refresh();
    });
  });
  for (const [box, layer] of [['show-points', 'points'], ['show-boxes', 'boxes'], ['show-edges', 'edges'], ['show-cameras', 'cameras'], ['show-labels', 'labels']])
    $(box).addEventListener('change', (ev) => view.setLayerVisible(layer, ev.target.checked));
  $('show-unconfirmed').addEventListener('change', (ev) => view.setOptions({ showUnconfirmed: ev.target.checked }));
  $('true-colour').addEventListener('change', (ev) => view.setOptions({ trueColour: ev.target.checked }));
  $('detail-links').addEventListener('click', (ev) => {
    const id = Number(ev.target.dataset.nodeId);
    if (id) act(() => select(id));
  });
  // A click (not a drag of the orbit controls) picks the node under the pointer.
  let down = null;
  $('canvas').addEventListener('pointerdown', (ev) => { down = [ev.clientX, ev.clientY]; });
  $('canvas').addEventListener('pointerup', (ev) => {
    if (!down || Math.hypot(ev.clientX - down[0], ev.clientY - down[1]) > 4) return;
    act(() => select(view.pick(ev.clientX, ev.clientY)));
  });
}

async function start() {
  state.config = await api.config();
  applyRoleColours(state.config.role_colours);  // the exports' colours, before anything is drawn
  try {
    view = new SceneView($('canvas'));
  } catch (e) {
    message(`This browser cannot draw 3D (WebGL): ${e.message}`);
    throw e;
  }
  wire();
  await poll();
}

window.fsgViewer = {
  state,
  get view() { return view; },
  runQuery: (text) => serial(() => runQuery(text, true)),
  look: (text) => serial(() => runLook(text, true)),
  select: (id) => serial(() => select(id)),
  screenPosition: (id) => view.screenPosition(id),
  ready: start().then(() => true, (e) => { state.lastError = String(e.message || e); return false; }),
};
