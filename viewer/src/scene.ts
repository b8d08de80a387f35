// The three.js scene: structure, boxes, GCS, interest points, lidar, vehicles with trails, links and the
// selected vehicle's camera frustum. All buffers are allocated once; update() only writes into them.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import { vehicleColors, writeScoreColor } from './colors';
import type { Replay } from './replay';
import { PointRecords, type Derived } from './timeline';

// The photographers' camera (src/scenario/scenario.h CameraConfig defaults): 80° × 60°. Drawn 8 m long.
const HFOV = (80 * Math.PI) / 180;
const VFOV = (60 * Math.PI) / 180;
const FRUSTUM_LENGTH_M = 8;
const MAX_LIDAR_POINTS = 200_000;
const MAX_TRAIL_VERTICES = 4000;
const CORNER_SIGNS = [1, 1, -1, 1, -1, -1, 1, -1];

export class MissionScene {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera: THREE.PerspectiveCamera;
  readonly controls: OrbitControls;
  readonly structure: THREE.Mesh;
  readonly interestPoints: THREE.Points;
  readonly lidarPoints: THREE.Points;
  readonly markers: THREE.Mesh[] = [];
  readonly trails: THREE.Line[] = [];
  readonly links: THREE.LineSegments;
  readonly frustum: THREE.LineSegments;
  readonly colors: string[];
  readonly pointRecords: PointRecords;
  selected = 0;
  private readonly lidarStride: number;
  private readonly trailStride: number;
  private readonly deadMaterial = new THREE.MeshBasicMaterial({ color: 0x495057 });
  private readonly liveMaterials: THREE.MeshLambertMaterial[] = [];
  private readonly tmpDir = new THREE.Vector3();
  private readonly corners = new Float32Array(12);

  constructor(
    canvas: HTMLCanvasElement,
    private readonly replay: Replay,
    derived: Derived,
    antialias = true,
  ) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.scene.background = new THREE.Color(0xf1f3f5);
    this.camera = new THREE.PerspectiveCamera(50, 1, 0.5, 5000);
    this.camera.up.set(0, 0, 1); // the world is z-up
    this.controls = new OrbitControls(this.camera, canvas);
    this.colors = vehicleColors(replay.header.vehicles.map((v) => v.role));
    this.pointRecords = new PointRecords(replay, derived);

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f94, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(0.4, -0.6, 1);
    this.scene.add(sun);

    // Structure.
    const mesh = new THREE.BufferGeometry();
    mesh.setAttribute('position', new THREE.BufferAttribute(replay.vertices, 3));
    mesh.setIndex(new THREE.BufferAttribute(replay.triangles, 1));
    this.structure = new THREE.Mesh(
      mesh,
      new THREE.MeshLambertMaterial({ color: 0xb0b7bf, flatShading: true, side: THREE.DoubleSide }),
    );
    this.structure.userData.kind = 'structure';
    this.scene.add(this.structure);

    this.scene.add(this.makeBoxes());
    const gcs = new THREE.Mesh(new THREE.BoxGeometry(1.5, 1.5, 1.5), new THREE.MeshLambertMaterial({ color: 0x212529 }));
    gcs.position.set(replay.gcs[0], replay.gcs[1], replay.gcs[2] + 0.75);
    gcs.userData.kind = 'gcs';
    this.scene.add(gcs);

    // Interest points: one Points object, colour attribute rewritten as records change.
    const pointCount = replay.points.length / 6;
    const positions = new Float32Array(pointCount * 3);
    for (let i = 0; i < pointCount; i++) positions.set(replay.points.subarray(i * 6, i * 6 + 3), i * 3);
    const pointGeometry = new THREE.BufferGeometry();
    pointGeometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    const pointColors = new Float32Array(pointCount * 3);
    for (let i = 0; i < pointCount; i++) writeScoreColor(pointColors, i * 3, 0);
    pointGeometry.setAttribute('color', new THREE.BufferAttribute(pointColors, 3));
    this.interestPoints = new THREE.Points(
      pointGeometry,
      new THREE.PointsMaterial({ size: 4, sizeAttenuation: false, vertexColors: true }),
    );
    this.interestPoints.userData.kind = 'interest-points';
    this.scene.add(this.interestPoints);

    // Lidar: all hits in one buffer (decimated to at most MAX_LIDAR_POINTS), shown up to the frame.
    const lidarTotal = replay.lidar.length / 3;
    this.lidarStride = Math.max(1, Math.ceil(lidarTotal / MAX_LIDAR_POINTS));
    const kept = Math.ceil(lidarTotal / this.lidarStride);
    const lidarPositions = new Float32Array(kept * 3);
    for (let i = 0, j = 0; i < lidarTotal; i += this.lidarStride, j++) {
      lidarPositions.set(replay.lidar.subarray(i * 3, i * 3 + 3), j * 3);
    }
    const lidarGeometry = new THREE.BufferGeometry();
    lidarGeometry.setAttribute('position', new THREE.BufferAttribute(lidarPositions, 3));
    lidarGeometry.setDrawRange(0, 0);
    this.lidarPoints = new THREE.Points(
      lidarGeometry,
      new THREE.PointsMaterial({ size: 1.5, sizeAttenuation: false, color: 0x4c6ef5, transparent: true, opacity: 0.35 }),
    );
    this.lidarPoints.userData.kind = 'lidar';
    this.lidarPoints.frustumCulled = false;
    this.scene.add(this.lidarPoints);

    // Vehicles: a marker and a full-length trail each (drawRange grows with time).
    const n = replay.vehicleCount;
    const frameCount = replay.frames.length;
    this.trailStride = Math.max(1, Math.ceil(frameCount / MAX_TRAIL_VERTICES));
    const markerGeometry = new THREE.ConeGeometry(1.2, 3.2, 12).rotateZ(-Math.PI / 2); // points along +x
    for (let v = 0; v < n; v++) {
      const material = new THREE.MeshLambertMaterial({ color: this.colors[v], emissive: this.colors[v], emissiveIntensity: 0.3 });
      this.liveMaterials.push(material);
      const marker = new THREE.Mesh(markerGeometry, material);
      marker.userData.kind = 'vehicle';
      marker.userData.index = v;
      this.markers.push(marker);
      this.scene.add(marker);
      // Every trailStride-th frame (the marker covers the gap to the current frame).
      const trailVertices = Math.ceil(frameCount / this.trailStride);
      const trailPositions = new Float32Array(trailVertices * 3);
      for (let f = 0, j = 0; f < frameCount; f += this.trailStride, j++) {
        trailPositions.set(replay.vehicleState.subarray((f * n + v) * 8, (f * n + v) * 8 + 3), j * 3);
      }
      const trailGeometry = new THREE.BufferGeometry();
      trailGeometry.setAttribute('position', new THREE.BufferAttribute(trailPositions, 3));
      trailGeometry.setDrawRange(0, 1);
      const trail = new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({ color: this.colors[v] }));
      trail.userData.kind = 'trail';
      trail.frustumCulled = false;
      this.trails.push(trail);
      this.scene.add(trail);
    }

    // Links: at most one per node pair.
    const maxLinks = ((n + 1) * n) / 2;
    const linkGeometry = new THREE.BufferGeometry();
    linkGeometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(Math.max(1, maxLinks) * 6), 3));
    linkGeometry.setDrawRange(0, 0);
    this.links = new THREE.LineSegments(
      linkGeometry,
      new THREE.LineBasicMaterial({ color: 0x2f9e44, transparent: true, opacity: 0.7 }),
    );
    this.links.userData.kind = 'links';
    this.links.frustumCulled = false;
    this.scene.add(this.links);

    const frustumGeometry = new THREE.BufferGeometry();
    frustumGeometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(16 * 3), 3));
    this.frustum = new THREE.LineSegments(frustumGeometry, new THREE.LineBasicMaterial({ color: 0x212529 }));
    this.frustum.userData.kind = 'frustum';
    this.frustum.frustumCulled = false;
    this.scene.add(this.frustum);

    this.frameView();
  }

  private makeBoxes(): THREE.LineSegments {
    const edges = new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1));
    const unit = edges.getAttribute('position') as THREE.BufferAttribute;
    const count = this.replay.boxes.length / 15;
    const out = new Float32Array(count * unit.count * 3);
    const m = new THREE.Matrix4();
    const p = new THREE.Vector3();
    for (let b = 0; b < count; b++) {
      const o = b * 15;
      const box = this.replay.boxes;
      const [sx, sy, sz] = [box[o + 3], box[o + 4], box[o + 5]];
      // R (row-major) scaled by the size, then the centre.
      m.set(
        box[o + 6] * sx, box[o + 7] * sy, box[o + 8] * sz, box[o],
        box[o + 9] * sx, box[o + 10] * sy, box[o + 11] * sz, box[o + 1],
        box[o + 12] * sx, box[o + 13] * sy, box[o + 14] * sz, box[o + 2],
        0, 0, 0, 1,
      );
      for (let i = 0; i < unit.count; i++) {
        p.fromBufferAttribute(unit, i).applyMatrix4(m);
        out.set([p.x, p.y, p.z], (b * unit.count + i) * 3);
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(out, 3));
    const lines = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0x495057, transparent: true, opacity: 0.6 }));
    lines.userData.kind = 'boxes';
    return lines;
  }

  // Looks from the south-west, above, at the boxes (the mesh may include a large ground plane).
  frameView(): void {
    const bounds = new THREE.Box3();
    const b = this.replay.boxes;
    for (let o = 0; o < b.length; o += 15) {
      const half = Math.hypot(b[o + 3], b[o + 4], b[o + 5]) / 2;
      bounds.expandByPoint(new THREE.Vector3(b[o] - half, b[o + 1] - half, b[o + 2] - half));
      bounds.expandByPoint(new THREE.Vector3(b[o] + half, b[o + 1] + half, b[o + 2] + half));
    }
    if (bounds.isEmpty()) bounds.setFromObject(this.structure);
    bounds.expandByPoint(new THREE.Vector3(...this.replay.gcs));
    const sphere = bounds.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 10);
    this.controls.target.copy(sphere.center);
    this.camera.position.set(sphere.center.x - 0.9 * r, sphere.center.y - 1.25 * r, sphere.center.z + 0.75 * r);
    this.camera.far = 40 * r;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  resize(width: number, height: number): void {
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / Math.max(1, height);
    this.camera.updateProjectionMatrix();
  }

  // Shows frame `f`. Cost: O(vehicles + links + detections since the last frame), or O(points) on a jump back.
  update(f: number): void {
    const replay = this.replay;
    const n = replay.vehicleCount;
    const s = replay.vehicleState;
    for (let v = 0; v < n; v++) {
      const o = (f * n + v) * 8;
      const marker = this.markers[v];
      marker.position.set(s[o], s[o + 1], s[o + 2]);
      marker.rotation.set(s[o + 4], s[o + 5], s[o + 3], 'ZYX');
      marker.material = replay.alive[f * n + v] === 1 ? this.liveMaterials[v] : this.deadMaterial;
      this.trails[v].geometry.setDrawRange(0, Math.floor(f / this.trailStride) + 1);
    }

    const colorAttr = this.interestPoints.geometry.getAttribute('color') as THREE.BufferAttribute;
    const colors = colorAttr.array as Float32Array;
    const records = this.pointRecords.records;
    if (f !== this.pointRecords.currentFrame) {
      const all = this.pointRecords.seek(f, (p) => writeScoreColor(colors, p * 3, records[p]));
      if (all) for (let p = 0; p < records.length; p++) writeScoreColor(colors, p * 3, records[p]);
      colorAttr.needsUpdate = true;
    }

    this.lidarPoints.geometry.setDrawRange(0, Math.ceil(replay.frames[f].lidarEnd / this.lidarStride));

    const frame = replay.frames[f];
    const linkPositions = this.links.geometry.getAttribute('position') as THREE.BufferAttribute;
    const lp = linkPositions.array as Float32Array;
    let drawn = 0;
    const maxLinks = lp.length / 6;
    for (let i = frame.linkStart; i < frame.linkEnd && drawn < maxLinks; i++, drawn++) {
      this.nodePosition(f, replay.links[2 * i], lp, drawn * 6);
      this.nodePosition(f, replay.links[2 * i + 1], lp, drawn * 6 + 3);
    }
    this.links.geometry.setDrawRange(0, drawn * 2);
    linkPositions.needsUpdate = true;

    this.updateFrustum(f);
  }

  // Moves the markers between frame f and f + 1 for mission time t (smooth motion at any speed).
  interpolateMarkers(f: number, t: number): void {
    const replay = this.replay;
    const next = f + 1;
    if (next >= replay.frames.length) return;
    const t0 = replay.frames[f].time;
    const dt = replay.frames[next].time - t0;
    const alpha = dt > 0 ? Math.min(1, Math.max(0, (t - t0) / dt)) : 0;
    const n = replay.vehicleCount;
    const s = replay.vehicleState;
    for (let v = 0; v < n; v++) {
      const a = (f * n + v) * 8;
      const b = (next * n + v) * 8;
      this.markers[v].position.set(
        s[a] + alpha * (s[b] - s[a]),
        s[a + 1] + alpha * (s[b + 1] - s[a + 1]),
        s[a + 2] + alpha * (s[b + 2] - s[a + 2]),
      );
    }
    this.updateFrustum(f);
  }

  private nodePosition(f: number, node: number, out: Float32Array, offset: number): void {
    if (node === 0) {
      out[offset] = this.replay.gcs[0];
      out[offset + 1] = this.replay.gcs[1];
      out[offset + 2] = this.replay.gcs[2] + 1.5;
      return;
    }
    const o = (f * this.replay.vehicleCount + node - 1) * 8;
    const s = this.replay.vehicleState;
    out[offset] = s[o];
    out[offset + 1] = s[o + 1];
    out[offset + 2] = s[o + 2];
  }

  // The camera looks along heading yaw + gimbal yaw, pitched down by the gimbal pitch (the gimbal is
  // stabilised, so body roll and pitch are left out).
  // The apex is the selected marker's position (interpolated while playing).
  private updateFrustum(f: number): void {
    const n = this.replay.vehicleCount;
    const attr = this.frustum.geometry.getAttribute('position') as THREE.BufferAttribute;
    const out = attr.array as Float32Array;
    if (n === 0) return;
    const v = Math.min(this.selected, n - 1);
    const s = this.replay.vehicleState;
    const o = (f * n + v) * 8;
    const apex = this.markers[v].position;
    const yaw = s[o + 3] + s[o + 7];
    const pitch = s[o + 6];
    const forward = this.tmpDir.set(Math.cos(pitch) * Math.cos(yaw), Math.cos(pitch) * Math.sin(yaw), -Math.sin(pitch));
    // Right and up vectors of the image plane.
    const rx = Math.sin(yaw);
    const ry = -Math.cos(yaw);
    const ux = Math.sin(pitch) * Math.cos(yaw);
    const uy = Math.sin(pitch) * Math.sin(yaw);
    const uz = Math.cos(pitch);
    const w = Math.tan(HFOV / 2) * FRUSTUM_LENGTH_M;
    const h = Math.tan(VFOV / 2) * FRUSTUM_LENGTH_M;
    const ax = apex.x;
    const ay = apex.y;
    const az = apex.z;
    const corners = this.corners;
    for (let c = 0; c < 4; c++) {
      const a = CORNER_SIGNS[2 * c];
      const b = CORNER_SIGNS[2 * c + 1];
      corners[c * 3] = ax + forward.x * FRUSTUM_LENGTH_M + a * w * rx + b * h * ux;
      corners[c * 3 + 1] = ay + forward.y * FRUSTUM_LENGTH_M + a * w * ry + b * h * uy;
      corners[c * 3 + 2] = az + forward.z * FRUSTUM_LENGTH_M + b * h * uz;
    }
    let k = 0;
    for (let c = 0; c < 4; c++) {
      out[k++] = ax;
      out[k++] = ay;
      out[k++] = az;
      out[k++] = corners[c * 3];
      out[k++] = corners[c * 3 + 1];
      out[k++] = corners[c * 3 + 2];
    }
    for (let c = 0; c < 4; c++) {
      const d = (c + 1) % 4;
      out[k++] = corners[c * 3];
      out[k++] = corners[c * 3 + 1];
      out[k++] = corners[c * 3 + 2];
      out[k++] = corners[d * 3];
      out[k++] = corners[d * 3 + 1];
      out[k++] = corners[d * 3 + 2];
    }
    attr.needsUpdate = true;
  }

  render(): void {
    this.renderer.render(this.scene, this.camera);
  }
}
