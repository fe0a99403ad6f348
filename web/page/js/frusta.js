// Camera frusta in the 3D view. Today: the cameras that observed the selected
// node (from its observations). The same layer is where camera proposals of a
// later "look next" feature go: FrustaLayer.show() takes any list of poses.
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
  constructor(scene) {
    this.group = new THREE.Group();
    this.group.name = 'frusta';
    scene.add(this.group);
  }

  // poses: [{position: [x,y,z], direction: [x,y,z]}]; up: the scene's up vector.
  show(poses, up, colour = CAMERA_COLOUR) {
    this.clear();
    if (poses.length === 0) return;
    const points = [];
    for (const p of poses)
      points.push(...frustumLines(new THREE.Vector3(...p.position), new THREE.Vector3(...p.direction), up));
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
