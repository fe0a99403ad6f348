// The "Look" panel: /api/look's answer for the current query (`fsg look`,
// docs/planning.md): the nodes the answer is unsure about with why (the edge
// posterior or P(exists) below the bar), the proposed camera pose, or why
// there is nothing to look at. The 3D view draws the same answer
// (SceneView.setLook): the nodes and the pose's frustum in the look colour;
// "Go to view" puts its camera there, and "Back" where it was.

const xyz = (v) => `(${v.map((c) => Number(c).toFixed(3)).join(', ')})`;

function line(tag, className, text) {
  const el = document.createElement(tag);
  if (className) el.className = className;
  el.textContent = text;
  return el;
}

// What the answer is: 'nothing' (no row even with tentative nodes), 'decided',
// 'undecided' (with a view) or 'no-view' (undecided, but no feasible pose).
export function lookState(look) {
  if (look.rows === 0) return 'nothing';
  if (look.decided) return 'decided';
  return look.view ? 'undecided' : 'no-view';
}

// The "Go to view" button: moves the 3D view's camera to the proposed pose,
// then reads "Back" and returns it to where it was. camera: {atPose(),
// go(view), back()} (main.js, over SceneView.goToPose / leavePose).
function poseButton(view, camera) {
  const button = line('button', '', '');
  button.type = 'button';
  button.id = 'look-go';
  const label = () => {
    const at = camera.atPose();
    button.textContent = at ? 'Back' : 'Go to view';
    button.title = at ? 'the camera back to where it was before "Go to view"'
      : 'the 3D view\'s camera to the proposed pose: from its position towards its look-at point, the scene\'s up kept up';
    button.dataset.atPose = String(at);
  };
  button.addEventListener('click', () => {
    if (camera.atPose()) camera.back();
    else camera.go(view);
    label();
  });
  label();
  return button;
}

// look: /api/look's body, or null to hide the panel; onPick(id) selects a node;
// camera: the "Go to view" hooks (poseButton).
export function renderLook(look, onPick, camera) {
  const panel = document.getElementById('proposals-panel');
  panel.replaceChildren();
  panel.classList.toggle('hidden', !look);
  if (!look) {
    delete panel.dataset.state;
    return;
  }
  panel.append(line('h2', '', 'Look next'));
  if (look.message) {  // no answer to look at (an empty query box)
    panel.dataset.state = 'message';
    panel.append(line('p', 'note look-message', look.message));
    return;
  }
  const state = lookState(look);
  panel.dataset.state = state;
  if (state === 'nothing' || state === 'decided') {
    panel.append(line('p', `look-message look-${state}`, look.reason));
    return;
  }
  if (look.used_tentative)
    panel.append(line('p', 'note', `no row without tentative nodes; with them: ${look.rows} row(s)`));
  const bar = Number(look.decided_probability).toFixed(2);
  panel.append(line('p', 'look-summary',
    `undecided: ${look.undecided_rows} of ${look.rows} row(s) (an edge, a node or a label match below p = ${bar})`));
  if (look.tentative_rows > 0)
    panel.append(line('p', 'note',
      `and ${look.tentative_rows} row(s) more were a tentative node real (P(exists) above ${(1 - Number(look.decided_probability)).toFixed(2)})`));
  const list = document.createElement('ol');
  list.id = 'look-targets';
  for (const t of look.targets) {
    const li = document.createElement('li');
    li.dataset.nodeId = t.id;
    li.append(line('span', 'look-target', `${t.label} #${t.id}`), line('div', 'row-reason', t.why));
    li.addEventListener('click', () => onPick(t.id));
    list.append(li);
  }
  panel.append(list);
  if (!look.view) {
    panel.append(line('p', 'look-message look-no-view', look.reason));
    return;
  }
  const v = look.view;
  panel.append(line('p', 'look-view',
    `view from ${xyz(v.position)} at ${xyz(v.look_at)}, ${Number(v.distance).toFixed(2)} m (scene frame, +z up)`));
  panel.append(line('p', 'note',
    `facing the front ${Number(v.front_alignment).toFixed(2)}, new direction ${Number(v.novelty).toFixed(2)}, ` +
    `unoccluded ${Math.round(100 * v.visible_fraction)}%`));
  if (camera) panel.append(poseButton(v, camera));
}
