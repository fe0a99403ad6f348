// The server's JSON endpoints (web/README.md). Every call resolves to the body;
// a 4xx/5xx rejects with an ApiError carrying the server's message and fields.

export class ApiError extends Error {
  constructor(status, body) {
    super(body && body.error ? body.error : `HTTP ${status}`);
    this.status = status;
    this.body = body || {};
  }
}

async function get(path) {
  const res = await fetch(path, { cache: 'no-store' });
  let body = null;
  try {
    body = await res.json();
  } catch (e) {
    body = { error: `HTTP ${res.status}: not JSON` };
  }
  if (!res.ok) throw new ApiError(res.status, body);
  return body;
}

// A query's scene by id in the store's '#N' form: a bare number could also be a scene's
// name (Store::find_scene_by_name_or_id refuses it then). /api/scenes/{id}/... take ids only.
const sceneRef = (sceneId) => encodeURIComponent(`#${sceneId}`);

export const api = {
  config: () => get('/api/config'),
  version: () => get('/api/version'),
  scenes: () => get('/api/scenes'),
  graph: (sceneId) => get(`/api/scenes/${encodeURIComponent(sceneId)}/graph`),
  points: (sceneId, max) => get(`/api/scenes/${encodeURIComponent(sceneId)}/points?max=${max}`),
  node: (id) => get(`/api/nodes/${encodeURIComponent(id)}`),
  query: (q, sceneId, limit, tentative = false, minP = null) =>
    get(`/api/query?q=${encodeURIComponent(q)}&scene=${sceneRef(sceneId)}&limit=${limit}${tentative ? '&tentative=1' : ''}` +
        (minP === null ? '' : `&min_p=${encodeURIComponent(minP)}`)),
  // `fsg look --json` for the query, with the query box's tentative and min p.
  look: (q, sceneId, tentative = false, minP = null) =>
    get(`/api/look?q=${encodeURIComponent(q)}&scene=${sceneRef(sceneId)}${tentative ? '&tentative=1' : ''}` +
        (minP === null ? '' : `&min_p=${encodeURIComponent(minP)}`)),
};
