// The 3D view: a scene's points coloured by role, node boxes, part edges as
// tubes whose width and opacity follow the posterior, remote edges dashed,
// orbit/pan/zoom around the scene with the scene's up vector up.
import * as THREE from '../vendor/three/build/three.module.js';
import { OrbitControls } from '../vendor/three/examples/jsm/controls/OrbitControls.js';
import { ANSWER_COLOUR, BACKGROUND, CHAIN_COLOUR, DIM_COLOUR, LOOK_COLOUR, SELECTED_COLOUR, roleColour } from './colors.js';
import { FrustaLayer } from './frusta.js';
import { LabelLayer } from './labels.js';
import { isUnconfirmed } from './node_status.js';

const Y = new THREE.Vector3(0, 1, 0);
const REMOTE_COLOUR = 0xd78ad7;
const EDGE_COLOUR = 0xdddddd;
const UNCONFIRMED_OPACITY = 0.25;
const PROPOSAL_DEPTH = 0.3;  // metres: the proposed view's frustum, larger than an observing camera's

export function edgeKey(child, parent) {
  return `${child}>${parent}`;
}

// Opacity and tube radius (fraction of the scene's size) of an edge with posterior p.
export function edgeStyle(posterior) {
  const p = Math.min(1, Math.max(0, Number(posterior) || 0));
  return { opacity: 0.15 + 0.85 * p, radius: 0.0006 + 0.0024 * p };
}

export class SceneView {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND);
    this.camera = new THREE.PerspectiveCamera(50, 1, 0.01, 1000);
    this.groups = {};
    for (const name of ['points', 'boxes', 'edges', 'pick']) {
      this.groups[name] = new THREE.Group();
      this.groups[name].name = name;
      this.scene.add(this.groups[name]);
    }
    this.groups.pick.visible = false;  // raycast targets only
    this.frusta = new FrustaLayer(this.scene);
    this.proposal = new FrustaLayer(this.scene, 'proposed-view');  // "Look": the pose it proposes
    this.look = new Set();   // "Look": the nodes the answer is unsure about
    this.labels = new LabelLayer(canvas.parentElement);
    this.selected = null;    // the selected node's id: drawn apart from the other answers
    this.beforePose = null;  // "Go to view": where the camera was, while it is at the proposed pose
    this.up = new THREE.Vector3(0, 0, 1);
    this.nodes = new Map();  // id -> {node, box, pick, points}
    this.edges = [];         // [{edge, object}]
    this.highlight = { answers: new Set(), chain: new Set(), edges: new Set() };
    this.options = { showUnconfirmed: true, trueColour: false };
    this.sceneId = null;
    this.size = 1;
    this.makeControls();
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
  }

  makeControls() {
    if (this.controls) this.controls.dispose();
    this.camera.up.copy(this.up);  // OrbitControls orbits around camera.up, read at construction
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener('change', () => this.render());
    this.controls.addEventListener('start', () => { this.userMoved = true; });
  }

  resize() {
    const el = this.canvas.parentElement;
    const w = Math.max(1, el.clientWidth), h = Math.max(1, el.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.labels.place(this.camera, this.canvas);
  }

  // graph: /api/scenes/{id}/graph. Keeps the camera unless the scene changed.
  setGraph(graph) {
    const newScene = graph.scene.id !== this.sceneId;
    this.sceneId = graph.scene.id;
    const up = new THREE.Vector3(...graph.scene.up);
    if (up.lengthSq() > 0 && !up.normalize().equals(this.up)) {
      this.up.copy(up);
      this.makeControls();
    }
    this.clearGroup(this.groups.boxes);
    this.clearGroup(this.groups.pick);
    const oldPoints = this.nodes;
    this.nodes = new Map();
    const bounds = new THREE.Box3();
    for (const node of graph.nodes) {
      const entry = { node, points: null };
      const { box, pick } = this.boxObjects(node);
      entry.box = box;
      entry.pick = pick;
      this.groups.boxes.add(box);
      this.groups.pick.add(pick);
      const old = oldPoints.get(node.id);
      if (old && old.points) entry.points = old.points;  // points come separately (setPoints)
      this.nodes.set(node.id, entry);
      bounds.expandByPoint(new THREE.Vector3(...node.box.min)).expandByPoint(new THREE.Vector3(...node.box.max));
    }
    for (const [id, old] of oldPoints) if (!this.nodes.has(id) && old.points) this.disposeObject(this.groups.points, old.points);
    this.size = bounds.isEmpty() ? 1 : Math.max(0.1, bounds.getSize(new THREE.Vector3()).length());
    this.bounds = bounds;
    this.setEdges(graph.edges);
    // Until the user moves the camera, it keeps the whole (growing) map in view.
    if (newScene) {
      this.userMoved = false;
      this.beforePose = null;  // a pose of the old scene
    }
    if (!this.userMoved) this.fit(graph.cameras);
    this.applyStyles();
  }

  boxObjects(node) {
    const ob = node.oriented_box;
    const min = new THREE.Vector3(...node.box.min), max = new THREE.Vector3(...node.box.max);
    const size = ob ? new THREE.Vector3(...ob.half_extents).multiplyScalar(2) : max.clone().sub(min);
    size.set(Math.max(size.x, 0.004), Math.max(size.y, 0.004), Math.max(size.z, 0.004));
    const geometry = new THREE.BoxBufferGeometry(size.x, size.y, size.z);
    const centre = ob ? new THREE.Vector3(...ob.center) : min.clone().add(max).multiplyScalar(0.5);
    const box = new THREE.LineSegments(new THREE.EdgesGeometry(geometry),
      new THREE.LineBasicMaterial({ color: roleColour(node.role), transparent: true }));
    const pick = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ side: THREE.DoubleSide }));
    for (const o of [box, pick]) {
      o.position.copy(centre);
      if (ob) o.quaternion.set(...ob.rotation_xyzw);
      o.userData.nodeId = node.id;
      o.userData.volume = size.x * size.y * size.z;
    }
    return { box, pick };
  }

  setEdges(edges) {
    this.clearGroup(this.groups.edges);
    this.edges = [];
    for (const edge of edges) {
      const a = this.nodes.get(edge.child), b = this.nodes.get(edge.parent);
      if (!a || !b) continue;
      const from = new THREE.Vector3(...a.node.centroid), to = new THREE.Vector3(...b.node.centroid);
      const style = edgeStyle(edge.posterior);
      let object;
      if (edge.kind === 'remote') {
        const geometry = new THREE.BufferGeometry().setFromPoints([from, to]);
        object = new THREE.Line(geometry, new THREE.LineDashedMaterial({
          color: REMOTE_COLOUR, dashSize: this.size * 0.01, gapSize: this.size * 0.008, transparent: true }));
        object.computeLineDistances();
      } else {
        const length = Math.max(1e-6, from.distanceTo(to));
        const r = style.radius * this.size;
        const geometry = new THREE.CylinderBufferGeometry(r, r, length, 6, 1, true);
        object = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: EDGE_COLOUR, transparent: true, depthWrite: false }));
        object.position.copy(from).add(to).multiplyScalar(0.5);
        object.quaternion.setFromUnitVectors(Y, to.clone().sub(from).normalize());
      }
      object.userData = { edge, baseOpacity: style.opacity };
      this.groups.edges.add(object);
      this.edges.push({ edge, object });
    }
  }

  // points: /api/scenes/{id}/points
  setPoints(points) {
    this.clearGroup(this.groups.points);
    for (const entry of this.nodes.values()) entry.points = null;
    for (const p of points.nodes) {
      const entry = this.nodes.get(p.id);
      if (!entry || p.xyz.length === 0) continue;
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.Float32BufferAttribute(p.xyz, 3));
      if (p.rgb) geometry.setAttribute('color', new THREE.Float32BufferAttribute(p.rgb.map((c) => c / 255), 3));
      const material = new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, transparent: true });
      entry.points = new THREE.Points(geometry, material);
      entry.points.userData.nodeId = p.id;
      this.groups.points.add(entry.points);
    }
    this.applyStyles();
  }

  setHighlight(highlight) {
    this.highlight = highlight;
    this.applyStyles();
  }

  // look: /api/look's answer (its targets and proposed view), or null to clear.
  setLook(look) {
    this.look = new Set(look ? look.targets.map((t) => t.id) : []);
    const v = look && look.view;
    const poses = v ? [{ position: v.position, lookAt: v.look_at,
      direction: v.look_at.map((c, i) => c - v.position[i]) }] : [];
    this.proposal.show(poses, this.up, LOOK_COLOUR, PROPOSAL_DEPTH);
    this.applyStyles();
  }

  // "Go to view": the camera to a proposed pose (/api/look's view: position
  // and look-at point, scene frame), the scene's up kept up; the orbit then
  // turns about the look-at point. The first call remembers where the camera
  // was, for leavePose().
  goToPose(pose) {
    if (!this.beforePose)
      this.beforePose = { position: this.camera.position.clone(), target: this.controls.target.clone(),
        near: this.camera.near, far: this.camera.far, userMoved: this.userMoved };
    const position = new THREE.Vector3(...pose.position), target = new THREE.Vector3(...pose.look_at);
    const distance = Math.max(1e-3, position.distanceTo(target));
    // The pose's own depth range: the looked-at nodes are `distance` away, the room a few times that.
    this.camera.near = Math.min(this.camera.near, distance / 20);
    this.camera.far = Math.max(this.camera.far, distance * 20);
    this.camera.updateProjectionMatrix();
    this.camera.up.copy(this.up);
    this.camera.position.copy(position);
    this.controls.target.copy(target);
    this.userMoved = true;  // a refresh after a commit keeps the camera at the pose
    this.controls.update();
    this.render();
  }

  atPose() {
    return !!this.beforePose;
  }

  // Back to where the camera was before goToPose (false: it was not at a pose).
  leavePose() {
    const b = this.beforePose;
    if (!b) return false;
    this.beforePose = null;
    this.camera.near = b.near;
    this.camera.far = b.far;
    this.camera.updateProjectionMatrix();
    this.camera.position.copy(b.position);
    this.controls.target.copy(b.target);
    this.userMoved = b.userMoved;
    this.controls.update();
    this.render();
    return true;
  }

  // The Look answer is gone: the camera stays where it is, with nothing to go back to.
  forgetPose() {
    this.beforePose = null;
  }

  setSelected(id) {
    this.selected = id;
    this.applyStyles();
  }

  setOptions(options) {
    Object.assign(this.options, options);
    this.applyStyles();
  }

  setLayerVisible(name, visible) {
    if (name === 'cameras') this.frusta.group.visible = visible;  // observing cameras; the proposal stays
    else if (name === 'labels') this.labels.setVisible(visible);
    else this.groups[name].visible = visible;
    this.render();
  }

  isShown(id) {
    const entry = this.nodes.get(id);
    return !!entry && (this.options.showUnconfirmed || !isUnconfirmed(entry.node));
  }

  // Colours and opacities from roles, the highlight and the unconfirmed toggle.
  applyStyles() {
    const h = this.highlight;
    const active = h.answers.size > 0 || this.look.size > 0;
    for (const [id, e] of this.nodes) {
      const unconfirmed = isUnconfirmed(e.node);
      const shown = this.isShown(id);
      const selected = id === this.selected;
      const looked = this.look.has(id);
      const colour = selected ? SELECTED_COLOUR : looked ? LOOK_COLOUR : h.answers.has(id) ? ANSWER_COLOUR
        : h.chain.has(id) ? CHAIN_COLOUR : roleColour(e.node.role);
      const faded = unconfirmed ? UNCONFIRMED_OPACITY : 1;
      const dimmed = active && !selected && !looked && !h.answers.has(id) && !h.chain.has(id);
      e.box.visible = shown;
      e.pick.userData.shown = shown;
      // Outside a query's answers and chains, boxes go grey and points keep
      // their role colour, fainter: the answer stands out, the scene stays legible.
      e.box.material.color.setHex(dimmed ? DIM_COLOUR : colour);
      e.box.material.opacity = faded * (dimmed ? 0.5 : 1);
      if (e.points) {
        const m = e.points.material;
        e.points.visible = shown;
        const rgb = this.options.trueColour && e.points.geometry.getAttribute('color');
        m.vertexColors = rgb && !h.answers.has(id) ? THREE.VertexColors : THREE.NoColors;
        m.color.setHex(m.vertexColors === THREE.VertexColors ? 0xffffff : colour);
        m.size = selected ? 5 : looked || h.answers.has(id) ? 4 : 2;
        m.opacity = faded * (dimmed ? 0.35 : 1);
        m.needsUpdate = true;
      }
    }
    for (const { edge, object } of this.edges) {
      object.visible = this.isShown(edge.child) && this.isShown(edge.parent);
      const onChain = h.edges.has(edgeKey(edge.child, edge.parent));
      const base = edge.kind === 'remote' ? REMOTE_COLOUR : EDGE_COLOUR;
      object.material.color.setHex(onChain ? CHAIN_COLOUR : base);
      object.material.opacity = onChain ? 1 : object.userData.baseOpacity * (active ? 0.35 : 1);
    }
    this.labels.set(this.labelled());
    this.render();
  }

  // The nodes that get a text label: with a query, its answers and their chains
  // (and Look's undecided nodes); without one, the objects and carriers (units
  // would bury them); the selected node always. Only nodes that are drawn.
  labelled() {
    const h = this.highlight;
    const out = [];
    for (const [id, e] of this.nodes) {
      if (!this.isShown(id)) continue;
      let kind = null;
      if (id === this.selected) kind = 'selected';
      else if (this.look.has(id)) kind = 'look';
      else if (h.answers.has(id)) kind = 'answer';
      else if (h.chain.has(id)) kind = 'chain';
      else if (h.answers.size === 0 && this.look.size === 0 && e.node.role !== 'unit' && !isUnconfirmed(e.node)) kind = 'plain';
      if (kind) out.push({ node: e.node, kind });
    }
    return out;
  }

  // Frames the scene from where its cameras were (or its reference view), up kept up.
  fit(cameras) {
    if (!this.bounds || this.bounds.isEmpty()) return;
    const centre = this.bounds.getCenter(new THREE.Vector3());
    let dir;  // from the centre towards the eye
    if (cameras && cameras.mean_position) dir = new THREE.Vector3(...cameras.mean_position).sub(centre);
    else if (cameras && cameras.reference_direction) dir = new THREE.Vector3(...cameras.reference_direction).negate();
    else dir = new THREE.Vector3(0, -1, 0);  // any side; made horizontal below
    dir.addScaledVector(this.up, -dir.dot(this.up));  // horizontal, then lifted
    if (dir.lengthSq() < 1e-9) dir = new THREE.Vector3().crossVectors(this.up, new THREE.Vector3(1, 0, 0));
    if (dir.lengthSq() < 1e-9) dir = new THREE.Vector3().crossVectors(this.up, new THREE.Vector3(0, 1, 0));
    dir.normalize().addScaledVector(this.up, 0.6).normalize();
    // The bounding sphere fits the narrower of the two fields of view.
    const half = Math.min((this.camera.fov * Math.PI) / 360,
      Math.atan(Math.tan((this.camera.fov * Math.PI) / 360) * this.camera.aspect));
    let distance = (this.size / 2) / Math.sin(half);
    this.camera.near = distance / 200;
    this.camera.far = distance * 20;
    this.camera.updateProjectionMatrix();
    // The sphere is loose for a long row of cabinets: move in until the box's
    // corners fill 90% of the view (a few steps; the ratio is close to linear).
    const { min, max } = this.bounds;
    const corners = [];
    for (const x of [min.x, max.x]) for (const y of [min.y, max.y]) for (const z of [min.z, max.z]) corners.push(new THREE.Vector3(x, y, z));
    for (let step = 0; step < 4; step++) {
      this.camera.position.copy(centre).addScaledVector(dir, distance);
      this.camera.lookAt(centre);
      this.camera.updateMatrixWorld();
      const extent = Math.max(...corners.map((c) => { const p = c.clone().project(this.camera); return Math.max(Math.abs(p.x), Math.abs(p.y)); }));
      if (!(extent > 0.2 && extent < 5)) break;
      distance *= extent / 0.9;
    }
    this.camera.position.copy(centre).addScaledVector(dir, distance);
    this.controls.target.copy(centre);
    this.controls.update();
  }

  // The node under a click (client coordinates): the smallest box the ray meets.
  pick(clientX, clientY) {
    const rect = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.setFromCamera(ndc, this.camera);
    const hits = ray.intersectObjects(this.groups.pick.children).filter((h) => h.object.userData.shown);
    if (hits.length === 0) return null;
    hits.sort((a, b) => a.object.userData.volume - b.object.userData.volume || a.distance - b.distance);
    return hits[0].object.userData.nodeId;
  }

  // Where a node's centroid is drawn, in client coordinates (null when off screen).
  screenPosition(id) {
    const e = this.nodes.get(id);
    if (!e) return null;
    const p = new THREE.Vector3(...e.node.centroid).project(this.camera);
    if (Math.abs(p.x) > 1 || Math.abs(p.y) > 1 || p.z > 1) return null;
    const rect = this.canvas.getBoundingClientRect();
    return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
  }

  showCameras(observations) {
    this.frusta.show(observations.map((o) => ({ position: o.camera_position, direction: o.view_direction })), this.up);
    this.render();
  }

  clearGroup(group) {
    for (const child of [...group.children]) this.disposeObject(group, child);
  }

  disposeObject(group, object) {
    group.remove(object);
    if (object.geometry) object.geometry.dispose();
    if (object.material) object.material.dispose();
  }
}
