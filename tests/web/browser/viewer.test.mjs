// The viewer in a real browser (Debian's chromium, driven by puppeteer-core):
//  1. `fsg view` on an empty database, then `fsg ingest` of the bundled example
//     while the page is open: the page must refresh during the ingest and end
//     with the final graph;
//  2. a query typed into the query box highlights exactly the CLI's answer ids;
//  3. clicking an answer opens its detail with the stored candidate posteriors,
//     their history and its observing cameras;
//  4. a screenshot is saved and the canvas is checked not to be blank;
//  5. retired nodes are faded, and the tentative/retired toggle hides them;
//  6. the RGB and layer toggles; 7. orbit and zoom keep the scene's up; 8. explain;
//  9. a malformed query shows the CLI's caret error (same column) inline;
// 10. a second scene arrives; a query `in scene` switches to it; its remote edge
//     is dashed and part edges widen with the posterior;
// 11. (issue 24) role colours are the DOT export's (served by /api/config); text
//     labels follow the query and their toggle; the selected answer is drawn apart
//     and a new query clears it and its frusta; the candidate chart says what it
//     is over and shows the carrier decision; "include tentative" beside Run;
//     near misses and the "min p" field (issue 21);
// 12. (issue 21) Look, by its button and by Shift+Enter: the panel lists the
//     CLI's `fsg look --json` targets, they are drawn in the look colour, the
//     proposed pose is a frustum of its own with a line to its look-at point; a
//     decided answer (and one without a feasible pose) says so; the next query
//     clears it; "Go to view" puts the camera at the proposed pose (its position,
//     looking at its look-at point, the scene's up up) and "Back" where it was.
// Usage: node viewer.test.mjs --fsg BIN --source DIR --out DIR [--chromium PATH]
// Exits 77 (ctest: skipped) when chromium is absent.
import { spawn, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import process from 'node:process';

const QUERY = 'handle <- drawer[top] <- cabinet';
const MALFORMED = 'handle <- drawer[top <- cabinet';
const TIMEOUT_MS = 60000;

function arg(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
}
const fsgBin = arg('fsg');
const sourceDir = arg('source');
const outDir = arg('out');
const chromium = arg('chromium', process.env.FSG_CHROMIUM || '/usr/bin/chromium');
const screenshot = arg('screenshot', path.join(outDir, 'viewer.png'));

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
}
function fatal(what) {
  console.error(`FAIL ${what}`);
  process.exit(1);
}

if (!fs.existsSync(chromium)) {
  console.log(`SKIP: no chromium at ${chromium} (scripts/install-deps.sh installs Debian's chromium)`);
  process.exit(77);
}
let puppeteer;
try {
  puppeteer = (await import('puppeteer-core')).default;
} catch (e) {
  fatal(`puppeteer-core is not installed in tests/web/browser: run scripts/install-deps.sh (${e.message})`);
}

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'fsg-viewer-test-'));
const db = path.join(tmp, 'kitchen.fsg');
const fsg = (...args) => execFileSync(fsgBin, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], timeout: 120000 });
const fsgFailure = (...args) => {
  try {
    fsg(...args);
    return null;
  } catch (e) {
    return e.stderr.toString();
  }
};
const sortNum = (a) => [...a].map(Number).sort((x, y) => x - y);
const sameList = (a, b) => JSON.stringify(sortNum(a)) === JSON.stringify(sortNum(b));

// A default ingest of the example leaves tentative nodes and retired (merged)
// duplicates: the page draws both faded.
fsg('init', db);

// ---- the server: a free port, and a fast poll so the test sees each batch ----
const server = spawn(fsgBin, ['view', db, '--port', '0', '--poll-ms', '100'], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve, reject) => {
  let out = '';
  server.stdout.on('data', (d) => {
    out += d;
    const m = out.match(/at (http:\/\/\S+)/);
    if (m) resolve(m[1]);
  });
  server.on('exit', (code) => reject(new Error(`fsg view exited with ${code} before printing its URL`)));
  setTimeout(() => reject(new Error('fsg view printed no URL')), 20000);
}).catch((e) => fatal(e.message));
console.log(`server: ${url}`);

const userDataDir = fs.mkdtempSync(path.join(tmp, 'chromium-'));
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  pipe: true,
  userDataDir,
  defaultViewport: { width: 1100, height: 640 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const cleanup = async () => {
  await browser.close().catch(() => {});
  if (server.exitCode === null) server.kill('SIGTERM');
};

let page = null;
try {
  page = await browser.newPage();
  page.setDefaultTimeout(TIMEOUT_MS);
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  // The refused query's 400 is expected (the browser logs every 4xx fetch).
  page.on('console', (m) => {
    if (m.type() === 'error' && !(m.text().includes('status of 400') && /\/api\/(query|look)\?/.test(m.location().url || '')))
      pageErrors.push(`${m.text()} (${m.location().url})`);
  });
  await page.goto(url);
  check(await page.evaluate(() => window.fsgViewer.ready), 'page started (WebGL and the API answered)');
  await page.waitForFunction(() => document.getElementById('status').textContent.includes('waiting'));
  check(true, 'an empty database shows "waiting for data"');

  // ---- 1. live refresh while an ingest commits one frame at a time ----
  const seq = path.join(sourceDir, 'examples', 'kitchen-sequence');
  const ingest = spawn(fsgBin, ['ingest', db, seq, '--batch', '1', '--quiet'], { stdio: 'inherit' });
  const ingestCode = await new Promise((resolve) => ingest.on('exit', resolve));
  check(ingestCode === 0, 'fsg ingest of the bundled example exited 0');
  const stats = JSON.parse(fsg('stats', db, '--json'));
  const finalNodes = stats.scenes[0].nodes.total;
  const finalEdges = stats.scenes[0].edges.total;
  await page.waitForFunction((n, e) => {
    const r = window.fsgViewer.state.refreshes.at(-1);
    return r && r.nodes === n && r.edges === e && window.fsgViewer.state.busy === 0;
  }, {}, finalNodes, finalEdges);
  const refreshes = await page.evaluate(() => window.fsgViewer.state.refreshes);
  const frames = new Set(refreshes.map((r) => r.frame).filter((f) => f !== null));
  check(frames.size >= 2, `the page refreshed during the ingest (frames seen: ${[...frames].join(', ')})`);
  check(true, `the page ends at the final graph (${finalNodes} nodes, ${finalEdges} edges)`);

  // ---- 11a. one role colour scheme: the page's boxes and legend are the DOT export's ----
  const dot = fsg('export', db, '--format', 'dot');
  const dotColour = {};
  for (const m of dot.matchAll(/\\n(object|carrier|unit) #\d+", shape=[^\]]*color="(#[0-9a-f]{6})"/g)) dotColour[m[1]] = m[2];
  const colours = await page.evaluate(() => {
    const v = window.fsgViewer.view;
    const byRole = {};
    for (const e of v.nodes.values()) {
      (byRole[e.node.role] ||= new Set()).add(`#${e.box.material.color.getHex().toString(16).padStart(6, '0')}`);
    }
    const swatch = (role) => getComputedStyle(document.querySelector(`.swatch.${role}`)).backgroundColor;
    return { config: window.fsgViewer.state.config.role_colours,
      boxes: Object.fromEntries(Object.entries(byRole).map(([r, s]) => [r, [...s]])),
      legend: { object: swatch('object'), carrier: swatch('carrier'), unit: swatch('unit') } };
  });
  const cssRgb = (hex) => `rgb(${parseInt(hex.slice(1, 3), 16)}, ${parseInt(hex.slice(3, 5), 16)}, ${parseInt(hex.slice(5, 7), 16)})`;
  check(['object', 'carrier', 'unit'].every((r) => dotColour[r] && colours.config[r] === dotColour[r]),
    `/api/config's role colours are the DOT export's (${JSON.stringify(dotColour)})`);
  check(Object.entries(colours.boxes).every(([r, s]) => s.length === 1 && s[0] === colours.config[r]) &&
    Object.keys(colours.boxes).length === 3, `every box is drawn in its role's colour (${JSON.stringify(colours.boxes)})`);
  check(['object', 'carrier', 'unit'].every((r) => colours.legend[r] === cssRgb(colours.config[r])),
    `the legend's swatches are the same colours (${JSON.stringify(colours.legend)})`);

  // ---- 11b. text labels without a query: the objects and carriers that are drawn ----
  const plainLabels = await page.evaluate(() => {
    const v = window.fsgViewer.view;
    const all = [...v.labels.elements.values()].map((el) => Number(el.dataset.nodeId));
    const expected = [...v.nodes.values()].filter((e) => e.node.role !== 'unit' && e.node.status === 'active' &&
      !e.node.tentative).map((e) => e.node.id);
    const texts = v.labels.shown().every((l) => l.text === `${v.nodes.get(l.id).node.label} #${l.id}`);
    return { all, expected, texts, shown: v.labels.shown().length };
  });
  check(sameList(plainLabels.all, plainLabels.expected) && plainLabels.shown > 0 && plainLabels.texts,
    `without a query, the ${plainLabels.expected.length} objects and carriers carry "label #id" labels ` +
    `(${plainLabels.shown} on screen)`);

  // ---- 2. a query typed into the box highlights the CLI's answers ----
  const cli = JSON.parse(fsg('query', db, QUERY, '--json'));
  const cliIds = cli.rows.map((r) => r.id);
  check(cliIds.length > 0, `the CLI answers "${QUERY}" with ${cliIds.length} rows`);
  const runs = await page.evaluate(() => window.fsgViewer.state.queryRuns);
  await page.click('#query-input', { clickCount: 3 });
  await page.type('#query-input', QUERY);
  await page.keyboard.press('Enter');
  await page.waitForFunction((n) => window.fsgViewer.state.queryRuns > n && window.fsgViewer.state.busy === 0, {}, runs);
  const shown = await page.evaluate(() => ({
    highlighted: window.fsgViewer.state.highlighted,
    listed: [...document.querySelectorAll('#rows li')].map((li) => Number(li.dataset.nodeId)),
    chains: [...document.querySelectorAll('#rows .row-chain')].map((c) => c.textContent),
    relations: [...document.querySelectorAll('#rows .row-relation')].map((c) => c.textContent),
    answerColoured: window.fsgViewer.state.highlighted.filter((id) =>
      window.fsgViewer.view.nodes.get(id).box.material.color.getHex() === 0xffd400).length,
  }));
  check(sameList(shown.highlighted, cliIds), `highlighted ids ${sortNum(shown.highlighted)} equal the CLI's ${sortNum(cliIds)}`);
  check(JSON.stringify(shown.listed) === JSON.stringify(cliIds), 'the side list shows the rows in the CLI\'s order');
  check(shown.answerColoured === cliIds.length, 'every answer box is drawn in the answer colour');
  check(shown.chains.length === cliIds.length && shown.chains.every((c) => c.includes('<-')),
    `each row shows its chain (${shown.chains[0]})`);
  // The relation text is the stored one of the answer's edge up its chain.
  const firstEdge = await page.evaluate((row) => {
    const e = window.fsgViewer.state.graph.edges.find((x) => x.child === row.path[0].id && x.parent === row.path[1].id);
    return e ? e.relation : null;
  }, cli.rows[0]);
  check(firstEdge && shown.relations[0] === firstEdge, `each row shows its relation text ("${shown.relations[0]}")`);
  const queryLabels = await page.evaluate(() => {
    const v = window.fsgViewer.view;
    return [...v.labels.elements.values()].map((el) => ({ id: Number(el.dataset.nodeId), kind: el.dataset.kind }));
  });
  const chainIds = new Set(cli.rows.flatMap((r) => r.path.map((p) => p.id)));
  check(sameList(queryLabels.map((l) => l.id), [...chainIds]) &&
    queryLabels.every((l) => l.kind === (cliIds.includes(l.id) ? 'answer' : 'chain')),
    `with the query, the labels are its ${cliIds.length} answers and the rest of their chains (${chainIds.size} in all)`);
  await page.click('#show-labels');
  const labelsOff = await page.evaluate(() => window.fsgViewer.view.labels.shown().length === 0 &&
    document.getElementById('labels').classList.contains('hidden'));
  await page.click('#show-labels');
  const labelsOn = await page.evaluate(() => window.fsgViewer.view.labels.shown().length > 0);
  check(labelsOff && labelsOn, 'the "labels" toggle hides and shows them');

  // ---- 3. click an answer: its detail, bars = stored candidates, cameras ----
  const target = cliIds[0];
  const at = await page.evaluate((id) => window.fsgViewer.screenPosition(id), target);
  check(at !== null, `answer #${target} is on screen`);
  await page.mouse.click(at.x, at.y);
  await page.waitForFunction(() => document.getElementById('detail').dataset.nodeId && window.fsgViewer.state.busy === 0);
  const clicked = await page.evaluate(() => Number(document.getElementById('detail').dataset.nodeId));
  check(clicked === target, `clicking answer #${target} selects it (selected #${clicked})`);
  const detail = JSON.parse(await page.evaluate(async (id) => JSON.stringify(await (await fetch(`/api/nodes/${id}`)).json()), clicked));
  const panel = await page.evaluate(() => ({
    label: document.querySelector('#detail-fields dd[data-field="label"]').textContent,
    role: document.querySelector('#detail-fields dd[data-field="role"]').textContent,
    observations: document.querySelector('#detail-fields dd[data-field="observations"]').textContent,
    bars: [...document.querySelectorAll('#candidates-chart rect.bar')].map((r) => Number(r.dataset.probability)),
    lines: document.querySelectorAll('#history-chart polyline.series').length,
    cameras: window.fsgViewer.view.frusta.count(),
  }));
  check(panel.label === detail.node.label && panel.role === detail.node.role &&
    panel.observations.startsWith(`${detail.observations.length} (frames `),
    `the panel shows ${panel.label} (${panel.role}), seen ${panel.observations}`);
  const stored = detail.candidates.map((c) => c.probability).sort((a, b) => b - a);
  check(panel.bars.length > 0 && JSON.stringify(panel.bars) === JSON.stringify(stored),
    `the bar chart shows the ${stored.length} stored candidate posteriors`);
  const historyParents = new Set(detail.history.map((h) => String(h.parent)));
  check(panel.lines === historyParents.size && panel.lines > 0, `the history chart has one line per candidate (${panel.lines})`);
  check(panel.cameras === Math.min(40, detail.observations.length) && panel.cameras > 0,
    `the observing cameras are drawn as frusta (${panel.cameras})`);

  // ---- 11c. the selected answer is drawn apart from the other answers ----
  const apart = await page.evaluate((id) => {
    const v = window.fsgViewer.view;
    const answers = window.fsgViewer.state.highlighted;
    return { selected: v.nodes.get(id).box.material.color.getHex(),
      others: answers.filter((a) => a !== id).map((a) => v.nodes.get(a).box.material.color.getHex()),
      rows: [...document.querySelectorAll('#rows li.selected')].map((li) => Number(li.dataset.nodeId)),
      label: v.labels.elements.get(id)?.dataset.kind };
  }, target);
  check(apart.selected === 0xffffff && apart.others.length === cliIds.length - 1 && apart.others.every((c) => c === 0xffd400),
    `the selected answer #${target} is white, the other ${apart.others.length} answers stay yellow`);
  check(JSON.stringify(apart.rows) === JSON.stringify([target]) && apart.label === 'selected',
    'its row (only) is marked selected, and so is its label');

  // ---- 11d. the candidate chart says what it is over, and the carrier decision beside it ----
  const chart = await page.evaluate(() => ({
    heading: document.getElementById('candidates-heading').textContent,
    caption: document.getElementById('candidates-caption').textContent.replace(/\s+/g, ' '),
    decision: document.getElementById('carrier-decision').textContent,
    outlined: [...document.querySelectorAll('#candidates-chart rect.chosen')].map((r) => r.dataset.parent),
    tooltips: [...document.querySelectorAll('#candidates-chart rect.bar title')].map((t) => t.textContent),
  }));
  const winner = detail.candidates.reduce((a, b) => (b.decision > a.decision ? b : a));
  const partParent = detail.parents.find((e) => e.kind === 'part');
  const name = (c) => (c.node ? `${c.node.label} #${c.parent}` : 'no parent');
  check(chart.heading.includes('objects') && chart.caption.includes('over the objects that could own this node') &&
    chart.caption.includes('Λ = L + log z'), `the chart says what it is over ("${chart.heading}")`);
  check(JSON.stringify(chart.outlined) === JSON.stringify([String(winner.parent)]) &&
    chart.tooltips.length === detail.candidates.length && chart.tooltips.every((t) => /^z = [\d.]+, L = -?[\d.]+, Λ = -?[\d.]+, seen together in \d+ frames$/.test(t)),
    `the highest-Λ candidate (${name(winner)}) is outlined; every bar explains z, L and Λ`);
  check(partParent && partParent.node.role === 'carrier' &&
    chart.decision === `Parent: ${partParent.node.label} #${partParent.parent} (carrier), by the carrier decision ` +
      `(stage 4: the carrier that best fits the unit, by the map's prior and 3D proximity); stage 3 chose ` +
      `${name(winner)} (highest Λ = ${winner.decision.toFixed(2)}) at the object level.`,
    `beside it, the carrier decision: "${chart.decision}"`);
  const carrierId = partParent.parent;
  await page.evaluate((id) => window.fsgViewer.select(id), carrierId);
  const carrierDetail = JSON.parse(await page.evaluate(async (id) => JSON.stringify(await (await fetch(`/api/nodes/${id}`)).json()), carrierId));
  const carrierText = await page.$eval('#carrier-decision', (e) => e.textContent);
  const carrierWinner = carrierDetail.candidates.length ? carrierDetail.candidates.reduce((a, b) => (b.decision > a.decision ? b : a)) : null;
  const carrierParent = carrierDetail.parents.find((e) => e.kind === 'part');
  check(carrierWinner && carrierParent && carrierParent.parent === carrierWinner.parent &&
    carrierText === `Parent: ${carrierParent.node.label} #${carrierParent.parent} (${carrierParent.node.role}), the candidate with the highest Λ.`,
    `a carrier's parent is its highest-Λ candidate: "${carrierText}"`);
  await page.evaluate((id) => window.fsgViewer.select(id), target);

  // A row of the side list selects its node too.
  await page.evaluate(() => window.fsgViewer.select(null));
  await page.click('#rows li');
  await page.waitForFunction((id) => document.getElementById('detail').dataset.nodeId === String(id) &&
    window.fsgViewer.state.busy === 0, {}, cliIds[0]);
  check(true, 'clicking a row opens its node');

  // ---- 4. the screenshot a person looks at (an answer and its detail); the canvas is not blank ----
  await page.screenshot({ path: screenshot });
  const canvas = await page.evaluate(() => {
    const c = document.getElementById('canvas');
    const t = document.createElement('canvas');
    t.width = c.width;
    t.height = c.height;
    const ctx = t.getContext('2d');
    ctx.drawImage(c, 0, 0);
    const d = ctx.getImageData(0, 0, t.width, t.height).data;
    const bg = [0x1b, 0x1d, 0x22];
    let drawn = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 24) drawn++;
      colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    }
    return { fraction: drawn / (d.length / 4), colours: colours.size };
  });
  check(canvas.fraction > 0.01 && canvas.colours > 20,
    `the canvas is not blank (${(100 * canvas.fraction).toFixed(1)}% drawn, ${canvas.colours} colours)`);
  check(fs.statSync(screenshot).size > 10000, `screenshot saved: ${screenshot}`);

  // ---- 5. tentative / retired nodes: faded, and hidden by the toggle ----
  const faded = await page.evaluate(() => {
    const v = window.fsgViewer.view;
    const ids = [...v.nodes.values()].filter((e) => e.node.status !== 'active' || e.node.tentative).map((e) => e.node.id);
    return { ids, faded: ids.filter((id) => v.nodes.get(id).box.material.opacity < 0.5 && v.nodes.get(id).box.visible).length };
  });
  check(faded.ids.length > 0 && faded.faded === faded.ids.length, `${faded.ids.length} tentative or retired nodes are drawn faded`);
  await page.click('#show-unconfirmed');
  const hidden = await page.evaluate((ids) => ids.filter((id) => !window.fsgViewer.view.nodes.get(id).box.visible).length, faded.ids);
  check(hidden === faded.ids.length, 'unticking "tentative / retired" hides them');
  await page.click('#show-unconfirmed');

  // ---- 6. RGB colour, and the layer toggles ----
  await page.click('#true-colour');
  const rgb = await page.evaluate(() => {
    const v = window.fsgViewer.view;
    const plain = [...v.nodes.values()].filter((e) => e.points && !window.fsgViewer.state.highlighted.includes(e.node.id));
    return plain.length > 0 && plain.every((e) => e.points.material.vertexColors === 2);
  });
  check(rgb, 'the RGB toggle draws the stored point colours');
  await page.click('#true-colour');
  for (const [box, group] of [['show-points', 'points'], ['show-boxes', 'boxes'], ['show-edges', 'edges'], ['show-cameras', 'frusta']]) {
    const visible = () => page.evaluate((g) => window.fsgViewer.view.scene.getObjectByName(g).visible, group);
    const before = await visible();
    await page.click(`#${box}`);
    const after = await visible();
    await page.click(`#${box}`);
    check(before === true && after === false && (await visible()) === true, `the "${box}" toggle hides and shows the ${group}`);
  }

  // ---- 7. orbit and zoom keep the scene's up vector up ----
  const cam = () => page.evaluate(() => {
    const v = window.fsgViewer.view;
    return { up: v.camera.up.toArray(), pos: v.camera.position.toArray(), dist: v.camera.position.distanceTo(v.controls.target) };
  });
  const sceneUp = await page.evaluate(() => window.fsgViewer.state.graph.scene.up);
  const c0 = await cam();
  check(JSON.stringify(c0.up) === JSON.stringify(sceneUp), `the camera's up is the scene's up (${sceneUp})`);
  const box = await page.$eval('#canvas', (c) => { const r = c.getBoundingClientRect(); return { x: r.x + r.width / 2, y: r.y + r.height / 2 }; });
  await page.mouse.move(box.x, box.y);
  await page.mouse.down();
  await page.mouse.move(box.x + 120, box.y + 30, { steps: 6 });
  await page.mouse.up();
  const c1 = await cam();
  check(JSON.stringify(c1.pos) !== JSON.stringify(c0.pos) && Math.abs(c1.dist - c0.dist) < 1e-6 * c0.dist &&
    JSON.stringify(c1.up) === JSON.stringify(sceneUp), 'dragging orbits around the target with up kept');
  await page.mouse.wheel({ deltaY: -300 });
  const c2 = await cam();
  check(c2.dist < c1.dist, `the wheel zooms in (${c1.dist.toFixed(2)} -> ${c2.dist.toFixed(2)} m)`);
  const selectedAfterDrag = await page.evaluate(() => window.fsgViewer.state.selected);
  check(selectedAfterDrag === target, 'a drag does not count as a click');
  const targetOf = () => page.evaluate(() => window.fsgViewer.view.controls.target.toArray());
  const t0 = await targetOf();
  await page.mouse.move(box.x, box.y);
  await page.mouse.down({ button: 'right' });
  await page.mouse.move(box.x + 80, box.y + 40, { steps: 6 });
  await page.mouse.up({ button: 'right' });
  const t1 = await targetOf();
  check(JSON.stringify(t1) !== JSON.stringify(t0), 'a right drag pans (the orbit target moves)');

  // ---- 8. explain answers with text ----
  const runs3 = await page.evaluate(() => window.fsgViewer.state.queryRuns);
  await page.click('#query-input', { clickCount: 3 });
  await page.type('#query-input', `explain ${QUERY}`);
  await page.keyboard.press('Enter');
  await page.waitForFunction((n) => window.fsgViewer.state.queryRuns > n && window.fsgViewer.state.busy === 0, {}, runs3);
  const plan = await page.$eval('#rows-text', (e) => e.textContent);
  const cliPlan = JSON.parse(fsg('query', db, `explain ${QUERY}`, '--json')).text;
  check(plan.length > 0 && plan === cliPlan, 'explain shows the CLI\'s plan text');
  // ---- 11e. the new query dropped the old selection and its frusta ----
  const afterNew = await page.evaluate(() => ({ selected: window.fsgViewer.state.selected,
    frusta: window.fsgViewer.view.frusta.count(), detail: document.getElementById('detail').classList.contains('hidden'),
    white: [...window.fsgViewer.view.nodes.values()].filter((e) => e.box.material.color.getHex() === 0xffffff).length }));
  check(selectedAfterDrag === target && afterNew.selected === null && afterNew.frusta === 0 && afterNew.detail &&
    afterNew.white === 0, 'running a new query clears the previous selection and its frusta');

  // ---- 11f. "include tentative" beside Run: the CLI's --tentative, and the empty note names it ----
  const tentativeNodes = JSON.parse(await page.evaluate(() => JSON.stringify(
    [...window.fsgViewer.view.nodes.values()].filter((e) => e.node.tentative === true).map((e) => e.node))));
  check(tentativeNodes.length > 0, `the ingest left ${tentativeNodes.length} tentative nodes`);
  const TENTATIVE = `="${tentativeNodes[0].label}"`;
  const withCli = JSON.parse(fsg('query', db, TENTATIVE, '--json', '--tentative')).rows.map((r) => r.id);
  const withoutCli = JSON.parse(fsg('query', db, TENTATIVE, '--json')).rows.map((r) => r.id);
  const runTyped = async (text) => {
    const n = await page.evaluate(() => window.fsgViewer.state.queryRuns);
    await page.click('#query-input', { clickCount: 3 });
    await page.type('#query-input', text);
    await page.keyboard.press('Enter');
    await page.waitForFunction((k) => window.fsgViewer.state.queryRuns > k && window.fsgViewer.state.busy === 0, {}, n);
  };
  await runTyped(TENTATIVE);
  const without = await page.evaluate(() => window.fsgViewer.state.highlighted);
  const runsT = await page.evaluate(() => window.fsgViewer.state.queryRuns);
  await page.click('#query-tentative');  // re-runs the query
  await page.waitForFunction((k) => window.fsgViewer.state.queryRuns > k && window.fsgViewer.state.busy === 0, {}, runsT);
  const withBox = await page.evaluate(() => window.fsgViewer.state.highlighted);
  check(sameList(without, withoutCli) && sameList(withBox, withCli) && withBox.includes(tentativeNodes[0].id),
    `ticking "include tentative" re-runs ${TENTATIVE} as --tentative does (${without.length} -> ${withBox.length} answers)`);
  await page.click('#query-tentative');
  await page.waitForFunction(() => window.fsgViewer.state.busy === 0);
  const EMPTY = `${TENTATIVE}[9 from left]`;
  const cliNote = JSON.parse(fsg('query', db, EMPTY, '--json')).note || '';
  await runTyped(EMPTY);
  const note = await page.$eval('#rows-note', (e) => e.textContent);
  check(cliNote.includes('ask for them with --tentative') &&
    note === cliNote.replace('--tentative', 'the "include tentative" box'),
    `an empty answer's note names the box, not the CLI flag ("${note}")`);

  // ---- 11g. near misses and "min p" (issue 21): the CLI's near_misses and --min-p ----
  const ONE_TENTATIVE = `#${tentativeNodes[0].id}`;  // left out as asked; its own near miss
  await runTyped(ONE_TENTATIVE);
  const cliMisses = JSON.parse(fsg('query', db, ONE_TENTATIVE, '--json')).near_misses.map((r) => r.id);
  const shownMisses = await page.$$eval('#rows li.near-miss', (l) => l.map((e) => Number(e.dataset.nodeId)));
  check(sameList(cliMisses, [tentativeNodes[0].id]) && sameList(shownMisses, cliMisses),
    `the near miss of ${ONE_TENTATIVE} (tentative) is listed as the CLI's (${shownMisses.length})`);
  const LOWQ = 'handle <<- *';
  const cliLow = JSON.parse(fsg('query', db, LOWQ, '--json', '--min-p', '0.1')).rows.map((r) => r.id);
  await runTyped(LOWQ);
  const runsM = await page.evaluate(() => window.fsgViewer.state.queryRuns);
  await page.$eval('#query-min-p', (e) => { e.value = '0.1'; e.dispatchEvent(new Event('change')); });
  await page.waitForFunction((k) => window.fsgViewer.state.queryRuns > k && window.fsgViewer.state.busy === 0, {}, runsM);
  const lowShown = await page.evaluate(() => window.fsgViewer.state.highlighted);
  check(sameList(lowShown, cliLow), `"min p" 0.1 re-runs ${LOWQ} as --min-p 0.1 does (${lowShown.length} answers)`);
  await page.$eval('#query-min-p', (e) => { e.value = '0.5'; e.dispatchEvent(new Event('change')); });
  await page.waitForFunction(() => window.fsgViewer.state.busy === 0);

  // ---- 12. Look (issue 21, item 5): `fsg look --json` for the query box, drawn ----
  const LOOK_COLOUR = 0xff4d4d;
  const lookCli = (q) => JSON.parse(fsg('look', db, q, '--json'));
  const runLookUi = async (text, shortcut) => {
    const n = await page.evaluate(() => window.fsgViewer.state.lookRuns);
    await page.click('#query-input', { clickCount: 3 });
    await page.type('#query-input', text);
    if (shortcut) {
      await page.keyboard.down('Shift');
      await page.keyboard.press('Enter');
      await page.keyboard.up('Shift');
    } else {
      await page.click('#query-look');
    }
    await page.waitForFunction((k) => window.fsgViewer.state.lookRuns > k && window.fsgViewer.state.busy === 0, {}, n);
  };
  const lookShown = () => page.evaluate((colour) => {
    const v = window.fsgViewer.view;
    const group = v.scene.getObjectByName('proposed-view');
    const lines = group.children[0];
    const pos = lines ? lines.geometry.getAttribute('position') : null;
    const panel = document.getElementById('proposals-panel');
    return { state: panel.dataset.state ?? null, hidden: panel.classList.contains('hidden'), text: panel.textContent,
      listed: [...document.querySelectorAll('#look-targets li')].map((li) => Number(li.dataset.nodeId)),
      frusta: v.proposal.count(), points: pos ? pos.count : 0, colour: lines ? lines.material.color.getHex() : null,
      apex: pos ? [pos.getX(0), pos.getY(0), pos.getZ(0)] : null,
      end: pos ? [pos.getX(pos.count - 1), pos.getY(pos.count - 1), pos.getZ(pos.count - 1)] : null,
      observing: v.frusta.count(), query: window.fsgViewer.state.query,
      coloured: [...v.nodes.values()].filter((e) => e.box.material.color.getHex() === colour).map((e) => e.node.id) };
  }, LOOK_COLOUR);
  const near = (a, b) => a && b && a.every((x, i) => Math.abs(x - b[i]) < 1e-4);
  // An undecided answer with a view (Shift+Enter): the CLI's targets, listed and
  // drawn, and its pose: a frustum (16 segment ends) and the line to the look-at point.
  const UNDECIDED = 'knob';
  const undecidedCli = lookCli(UNDECIDED);
  check(undecidedCli.decided === false && undecidedCli.view !== null,
    `fsg look says "${UNDECIDED}" is undecided and proposes a view (${undecidedCli.targets.length} targets)`);
  await runLookUi(UNDECIDED, true);
  const u = await lookShown();
  const cliTargets = undecidedCli.targets.map((t) => t.id);
  check(u.state === 'undecided' && !u.hidden && u.query === UNDECIDED && JSON.stringify(u.listed) === JSON.stringify(cliTargets),
    `Shift+Enter runs Look: the panel lists the CLI's targets in its order (${u.listed.join(', ')})`);
  check(undecidedCli.targets.every((t) => u.text.includes(`${t.label} #${t.id}`) && u.text.includes(t.why)),
    'each target is listed with its reason and probability (the CLI\'s "why")');
  check(sameList(u.coloured, cliTargets), `the undecided nodes are drawn in the look colour (${u.coloured.length})`);
  check(u.frusta === 1 && u.points === 18 && u.colour === LOOK_COLOUR && near(u.apex, undecidedCli.view.position) &&
    near(u.end, undecidedCli.view.look_at) && u.observing === 0,
    `the proposed pose is one frustum in its own colour at ${JSON.stringify(u.apex.map((x) => +x.toFixed(3)))} ` +
    'with a line to its look-at point, apart from the observing cameras');
  check(u.text.includes(`view from (${undecidedCli.view.position.map((x) => x.toFixed(3)).join(', ')})`),
    'the panel gives the pose as the CLI does');
  const lookShot = path.join(outDir, 'viewer-look.png');
  await page.screenshot({ path: lookShot });
  check(fs.statSync(lookShot).size > 10000, `screenshot of the Look answer saved: ${lookShot}`);
  // "Go to view": the camera at the proposed pose, looking at its look-at point,
  // the scene's up kept up; "Back": where it was, to the float.
  const cameraNow = () => page.evaluate(() => {
    const v = window.fsgViewer.view;
    const c = v.camera;
    const direction = c.getWorldDirection(c.position.clone());
    const button = document.getElementById('look-go');
    return { position: c.position.toArray(), target: v.controls.target.toArray(), direction: direction.toArray(),
      up: c.up.toArray(), sceneUp: window.fsgViewer.state.graph.scene.up, button: button ? button.textContent : null };
  });
  const unit = (a) => { const n = Math.hypot(...a); return a.map((x) => x / n); };
  const before = await cameraNow();
  check(before.button === 'Go to view' && !near(before.position, undecidedCli.view.position),
    `the panel offers "Go to view"; the camera is elsewhere (${before.position.map((x) => x.toFixed(2))})`);
  await page.click('#look-go');
  await page.waitForFunction(() => document.getElementById('look-go').textContent === 'Back');
  const atPose = await cameraNow();
  const wanted = unit(undecidedCli.view.look_at.map((x, i) => x - undecidedCli.view.position[i]));
  check(near(atPose.position, undecidedCli.view.position) && near(atPose.target, undecidedCli.view.look_at) &&
    near(atPose.direction, wanted) && near(atPose.up, unit(atPose.sceneUp)),
    `"Go to view" puts the camera at the CLI's pose ${JSON.stringify(atPose.position.map((x) => +x.toFixed(3)))}, ` +
    `looking at its look-at point, the scene's up up`);
  await page.click('#look-go');
  await page.waitForFunction(() => document.getElementById('look-go').textContent === 'Go to view');
  const back = await cameraNow();
  check(near(back.position, before.position) && near(back.target, before.target),
    '"Back" returns the camera to where it was');
  // Clicking a listed target selects it (white), the rest stay in the look colour.
  await page.click(`#look-targets li[data-node-id="${cliTargets[0]}"]`);
  await page.waitForFunction((id) => window.fsgViewer.state.selected === id && window.fsgViewer.state.busy === 0, {}, cliTargets[0]);
  const afterPick = await lookShown();
  check(afterPick.frusta === 1 && afterPick.observing > 0 && !afterPick.coloured.includes(cliTargets[0]),
    'clicking a target selects it and shows its observing cameras beside the proposal');
  // A decided answer (the button): said so, nothing drawn.
  const DECIDED = 'cabinet';
  const decidedCli = lookCli(DECIDED);
  await runLookUi(DECIDED, false);
  const d = await lookShown();
  check(decidedCli.decided === true && d.state === 'decided' && d.text.includes(decidedCli.reason) && d.frusta === 0 &&
    d.coloured.length === 0 && d.listed.length === 0, `Look on "${DECIDED}" says it is decided ("${decidedCli.reason}")`);
  // An undecided answer without a feasible pose, where the example has one: says why.
  const noView = ['handle', 'drawer', 'handle <- drawer'].find((q) => { const a = lookCli(q); return !a.decided && a.rows > 0 && !a.view; });
  if (noView) {
    const noViewCli = lookCli(noView);
    await runLookUi(noView, false);
    const nv = await lookShown();
    check(nv.state === 'no-view' && nv.text.includes(noViewCli.reason) && nv.frusta === 0 &&
      JSON.stringify(nv.listed) === JSON.stringify(noViewCli.targets.map((t) => t.id)),
      `Look on "${noView}" lists its targets and says no pose is feasible ("${noViewCli.reason}")`);
  } else {
    console.log('note: every undecided answer tried has a feasible view here; the no-view message is tested by WebLookBuilt.NoFeasiblePoseSaysWhy');
  }
  // A refused query: the caret error under the box, as for Run.
  await runLookUi('knob <- drawer[', false);
  const refused = await page.evaluate(() => !document.getElementById('query-error').classList.contains('hidden') &&
    document.getElementById('query-error').textContent.includes('^'));
  check(refused && (await lookShown()).hidden, 'Look on a malformed query shows the caret error and no answer');
  // The next query clears it.
  await runLookUi(UNDECIDED, false);
  check((await lookShown()).frusta === 1, 'Look again draws the proposal');
  await runTyped(DECIDED);
  const cleared2 = await lookShown();
  check(cleared2.hidden && cleared2.frusta === 0 && cleared2.coloured.length === 0, 'the next query clears the Look answer and its frustum');

  // ---- 9. a malformed query: the CLI's caret error, inline ----
  const cliError = fsgFailure('query', db, MALFORMED);
  const cliColumn = Number((cliError || '').match(/column (\d+)/)?.[1]);
  check(cliError !== null && cliColumn > 0, `the CLI refuses "${MALFORMED}" at column ${cliColumn}`);
  const runs2 = await page.evaluate(() => window.fsgViewer.state.queryRuns);
  await page.click('#query-input', { clickCount: 3 });
  await page.type('#query-input', MALFORMED);
  await page.keyboard.press('Enter');
  await page.waitForFunction((n) => window.fsgViewer.state.queryRuns > n && window.fsgViewer.state.busy === 0, {}, runs2);
  const err = await page.evaluate(() => {
    const pre = document.getElementById('query-error');
    const input = document.getElementById('query-input');
    return { visible: !pre.classList.contains('hidden'), text: pre.textContent, column: Number(pre.dataset.column),
      invalid: input.getAttribute('aria-invalid'), caret: input.selectionStart,
      highlighted: window.fsgViewer.state.highlighted.length };
  });
  check(err.visible && err.text.includes('^') && err.text.includes(MALFORMED), 'the caret error is shown under the query box');
  check(err.column === cliColumn && err.caret === cliColumn - 1, `it points at column ${err.column}, as the CLI does`);
  check(err.invalid === 'true' && err.highlighted === 0, 'the box is marked invalid and nothing is highlighted');


  // ---- 10. a second scene arrives: a query `in scene` switches to it ----
  fsg('import', db, path.join(sourceDir, 'examples', 'kitchen-graph.json'));
  await page.waitForFunction(() => document.querySelectorAll('#scene-select option').length === 2);
  check(true, 'an imported scene appears in the scene list');
  const REMOTE = 'switch <- "ceiling light" in scene "demo_kitchen"';
  const remoteIds = JSON.parse(fsg('query', db, REMOTE, '--json')).rows.map((r) => r.id);
  await page.click('#query-input', { clickCount: 3 });
  await page.type('#query-input', REMOTE);
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.fsgViewer.state.graph.scene.name === 'demo_kitchen' &&
    window.fsgViewer.state.highlighted.length > 0 && window.fsgViewer.state.busy === 0);
  const remote = await page.evaluate(() => {
    const v = window.fsgViewer.view;
    const edges = v.edges.map(({ edge, object }) => ({ kind: edge.kind, posterior: edge.posterior,
      material: object.material.type, colour: object.material.color.getHex(), opacity: object.userData.baseOpacity,
      radius: object.geometry.parameters ? object.geometry.parameters.radiusTop : null }));
    return { select: document.getElementById('scene-select').value, scene: window.fsgViewer.state.sceneId,
      highlighted: window.fsgViewer.state.highlighted, edges };
  });
  check(remote.select === String(remote.scene), 'the query switched the page (and its scene list) to demo_kitchen');
  check(sameList(remote.highlighted, remoteIds), `the remote answer ${sortNum(remoteIds)} is highlighted`);
  const dashed = remote.edges.filter((e) => e.kind === 'remote');
  check(dashed.length === 1 && dashed[0].material === 'LineDashedMaterial' && dashed[0].colour === 0x00c8e6,
    'the remote edge is dashed, and in the chain colour as part of the answer');
  const parts = remote.edges.filter((e) => e.kind === 'part').sort((a, b) => a.posterior - b.posterior);
  const lo = parts[0], hi = parts[parts.length - 1];
  const monotone = parts.every((e, i) => i === 0 || (e.radius >= parts[i - 1].radius && e.opacity >= parts[i - 1].opacity));
  check(parts.length === 29 && hi.posterior > lo.posterior && hi.radius > lo.radius && hi.opacity > lo.opacity && monotone,
    `part edges are wider and more opaque with the posterior (${lo.posterior}: r=${lo.radius.toFixed(4)}, ` +
    `${hi.posterior}: r=${hi.radius.toFixed(4)})`);
  await page.select('#scene-select', String(JSON.parse(fsg('scenes', db, '--json')).find((x) => x.name === 'kitchen-s3').id));
  await page.waitForFunction((n) => window.fsgViewer.state.graph.scene.name === 'kitchen-s3' &&
    window.fsgViewer.view.nodes.size === n && window.fsgViewer.state.busy === 0, {}, finalNodes);
  const cleared = await page.evaluate(() => window.fsgViewer.state.highlighted.length === 0 &&
    document.getElementById('query-input').value === '');
  check(cleared, 'the scene list switches back to the ingested scene, and clears the other scene\'s query');
  check(pageErrors.length === 0, `no errors in the page${pageErrors.length ? ': ' + pageErrors.join(' | ') : ''}`);
} catch (e) {
  check(false, `unexpected: ${e.stack || e}`);
  // What the page thought, to tell a slow machine from a broken page.
  const seen = page && await page.evaluate(() => JSON.stringify({
    status: document.getElementById('status').textContent, lastError: window.fsgViewer.state.lastError,
    busy: window.fsgViewer.state.busy, refreshes: window.fsgViewer.state.refreshes.slice(-5),
    sceneId: window.fsgViewer.state.sceneId, query: window.fsgViewer.state.query,
    input: document.getElementById('query-input').value, select: document.getElementById('scene-select').value,
    highlighted: window.fsgViewer.state.highlighted, runs: window.fsgViewer.state.queryRuns })).catch(() => null);
  console.log(`page state: ${seen}`);
} finally {
  await cleanup();
}
const code = await new Promise((resolve) => (server.exitCode !== null ? resolve(server.exitCode) : server.on('exit', resolve)));
check(code === 0, `fsg view exits 0 on SIGTERM (got ${code})`);
fs.rmSync(tmp, { recursive: true, force: true });
console.log(`${failures === 0 ? 'PASS' : 'FAIL'}: viewer browser test, ${failures} failures`);
process.exit(failures === 0 ? 0 : 1);
