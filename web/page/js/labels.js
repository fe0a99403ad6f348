// Text labels in the 3D view ("label #id" at each node's centroid), as RViz text
// markers: HTML elements over the canvas, moved to the projected centroids after
// every render. Which nodes get one is the caller's choice (SceneView.labelled):
// a screen of ~100 labels is unreadable, so with a query the answers and their
// chains are labelled, without one the objects and carriers.
import * as THREE from '../vendor/three/build/three.module.js';
import { css, roleColour } from './colors.js';

export class LabelLayer {
  constructor(container) {
    this.root = document.createElement('div');
    this.root.id = 'labels';
    container.append(this.root);
    this.elements = new Map();  // node id -> element
    this.visible = true;
  }

  // entries: [{node, kind: 'answer' | 'chain' | 'look' | 'selected' | 'plain'}]
  set(entries) {
    const keep = new Set();
    for (const { node, kind } of entries) {
      keep.add(node.id);
      let el = this.elements.get(node.id);
      if (!el) {
        el = document.createElement('span');
        el.className = 'label';
        el.dataset.nodeId = node.id;
        this.root.append(el);
        this.elements.set(node.id, el);
      }
      el.textContent = `${node.label} #${node.id}`;
      el.dataset.kind = kind;
      el.style.color = kind === 'plain' ? css(roleColour(node.role)) : '';
      el.centroid = new THREE.Vector3(...node.centroid);
    }
    for (const [id, el] of this.elements) {
      if (keep.has(id)) continue;
      el.remove();
      this.elements.delete(id);
    }
  }

  setVisible(visible) {
    this.visible = visible;
    this.root.classList.toggle('hidden', !visible);
  }

  // Moves each label to its centroid's place on the canvas; hides those behind
  // the camera or off the canvas.
  place(camera, canvas) {
    if (!this.visible) return;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    for (const el of this.elements.values()) {
      const p = el.centroid.clone().project(camera);
      const shown = p.z < 1 && Math.abs(p.x) <= 1 && Math.abs(p.y) <= 1;
      el.classList.toggle('off', !shown);
      if (shown) el.style.transform = `translate(${((p.x + 1) / 2) * w}px, ${((1 - p.y) / 2) * h}px)`;
    }
  }

  // The labels shown now (for the browser test).
  shown() {
    if (!this.visible) return [];
    return [...this.elements.values()].filter((el) => !el.classList.contains('off'))
      .map((el) => ({ id: Number(el.dataset.nodeId), text: el.textContent, kind: el.dataset.kind }));
  }
}
