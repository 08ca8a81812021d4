// Helpers that put poses on three.js objects. Typed structurally, so the
// package does not depend on three: any THREE.Object3D fits.

import type { Pose } from './index.js';

/** The part of `THREE.Object3D` the helpers use. */
export interface Object3DLike {
  position: { set(x: number, y: number, z: number): unknown };
  quaternion: { set(x: number, y: number, z: number, w: number): unknown };
}

/** Puts `pose` on `object` (position and quaternion); returns the object. */
export function applyPose<T extends Object3DLike>(object: T, pose: Pose): T {
  const [x, y, z] = pose.position;
  const [qx, qy, qz, qw] = pose.quaternion;
  object.position.set(x, y, z);
  object.quaternion.set(qx, qy, qz, qw);
  return object;
}

/** Puts `poses[i]` on `objects[i]` for every index both have. */
export function applyPoses(objects: readonly Object3DLike[], poses: readonly Pose[]): void {
  const n = Math.min(objects.length, poses.length);
  for (let i = 0; i < n; i++) applyPose(objects[i]!, poses[i]!);
}
