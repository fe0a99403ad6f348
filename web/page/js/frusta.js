// Camera frusta in the 3D view: the cameras that observed the selected node
// (from its observations), and, in a layer of its own, the pose "Look" proposes
// (/api/look), drawn larger in its own colour with a line to its look-at point.
import * as THREE from '../vendor/three/build/three.module.js';
import { CAMERA_COLOUR } from './colors.js';

// A pyramid from `position` looking along `direction`, `depth` metres deep.
export function frustumLines(position, direction, up, { depth = 0.12, fovDeg = 55, aspect = 4 / 3 } = {}) {
  const d = direction.clone().normalize();
  let right = new THREE.Vector3().crossVectors(d, up);
  if (right.lengthSq() < 1e-9) right = new THREE.Vector3().crossVectors(d, new THREE.Vector3(1, 0, 0));
  right.normalize();
  const top = new THREE.Vector3().crossVectors(right, d).normalize();
  const h = depth * Math.tan((fovDeg * Math.PI) / 360);
  const w = h * aspect;
  const centre = position.clone().addScaledVector(d, depth);
  const corners = [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([sx, sy]) =>
    centre.clone().addScaledVector(right, sx * w).addScaledVector(top, sy * h));
  const segments = [];
  for (let i = 0; i < 4; i++) {
    segments.push(position, corners[i]);
    segments.push(corners[i], corners[(i + 1) % 4]);
  }
  return segments;
}

export class FrustaLayer {
  constructor(scene, name = 'frusta') {
    this.group = new THREE.Group();
    this.group.name = name;
    scene.add(this.group);
  }

  // poses: [{position: [x,y,z], direction: [x,y,z], lookAt: [x,y,z] (optional: a
  // line from the position to it)}]; up: the scene's up vector; depth: metres.
  show(poses, up, colour = CAMERA_COLOUR, depth = 0.12) {
    this.clear();
    if (poses.length === 0) return;
    const points = [];
    for (const p of poses) {
      const position = new THREE.Vector3(...p.position);
      points.push(...frustumLines(position, new THREE.Vector3(...p.direction), up, { depth }));
      if (p.lookAt) points.push(position, new THREE.Vector3(...p.lookAt));
    }
    const geometry = new THREE.BufferGeometry().setFromPoints(points);
    const lines = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: colour }));
    lines.userData.count = poses.length;
    this.group.add(lines);
  }

  clear() {
    for (const child of [...this.group.children]) {
      child.geometry.dispose();
      child.material.dispose();
      this.group.remove(child);
    }
  }

  count() {
    return this.group.children.reduce((n, c) => n + (c.userData.count || 0), 0);
  }
}
