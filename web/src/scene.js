// The 3D view: a z-up scene (ROS frames as they are), orbit controls, a ground grid, the robot and its link frames.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildRobot } from './robot.js';

const MOVABLE = new Set(['revolute', 'continuous', 'prismatic']);

export function sliderRange(joint) {
  // Revolute and prismatic joints move within their limits, continuous joints over a full turn.
  if (joint.jointType === 'continuous') return [-Math.PI, Math.PI];
  const { lower, upper } = joint.limit;
  return [Number(lower) || 0, Number(upper) || 0];
}

function clamp(value, [min, max]) {
  return Math.min(max, Math.max(min, value));
}

function dispose(object) {
  object.traverse((node) => {
    if (node.geometry) node.geometry.dispose();
    const materials = Array.isArray(node.material) ? node.material : [node.material];
    materials.forEach((m) => m && m.dispose());
  });
}

export class View3D {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x2a2e35);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1000);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(1, 1, 0.8);
    this.scene.add(this.camera);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestRender());
    this.addLights();
    this.grid = new THREE.Group();
    this.scene.add(this.grid);
    this.robot = null;
    this.values = new Map();   // joint name -> value, kept across reloads
    this.framesVisible = false;
    this.frames = [];
    this.renders = 0;
    this.pending = false;
    this.shownVersion = -1;   // the model version in the scene, and the one last drawn on screen
    this.drawnVersion = -1;
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
  }

  addLights() {
    const sky = new THREE.HemisphereLight(0xffffff, 0x50555e, 1.2);
    sky.position.set(0, 0, 1);
    this.scene.add(sky);
    const key = new THREE.DirectionalLight(0xffffff, 1.8);
    key.position.set(-0.4, 0.6, 1);   // in camera space: from the upper left of the viewer
    this.camera.add(key);
    this.camera.add(key.target);
    key.target.position.set(0, 0, -1);
  }

  resize() {
    const box = this.canvas.parentElement.getBoundingClientRect();
    const width = Math.max(1, Math.floor(box.width));
    const height = Math.max(1, Math.floor(box.height));
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.renderer.render(this.scene, this.camera);
      this.renders += 1;
      this.drawnVersion = this.shownVersion;
    });
  }

  // Build the robot from URDF text; resolves once its meshes are loaded, then replaces the old one.
  async show(urdf, version) {
    const { robot, failures } = await buildRobot(urdf, () => this.requestRender());
    const first = this.robot === null;
    if (this.robot) {
      this.scene.remove(this.robot);
      dispose(this.robot);
    }
    this.robot = robot;
    this.shownVersion = version;
    this.scene.add(robot);
    this.applyValues();
    this.addFrames();
    robot.updateMatrixWorld(true);
    this.placeGrid();
    if (first) this.fit();
    this.requestRender();
    return failures;
  }

  movableJoints() {
    if (!this.robot) return [];
    return Object.values(this.robot.joints)
      .filter((j) => MOVABLE.has(j.jointType) && j.type !== 'URDFMimicJoint')
      .map((j) => ({ name: j.name, type: j.jointType, range: sliderRange(j), value: j.angle }));
  }

  applyValues() {
    for (const joint of this.movableJoints()) {
      const value = this.values.has(joint.name) ? this.values.get(joint.name) : 0;
      this.setJoint(joint.name, clamp(value, joint.range), false);
    }
  }

  setJoint(name, value, remember = true) {
    if (!this.robot || !(name in this.robot.joints)) return;
    this.robot.setJointValue(name, value);
    if (remember) this.values.set(name, value);
    this.requestRender();
  }

  resetJoints() {
    this.values.clear();
    this.applyValues();
  }

  addFrames() {
    const size = Math.max(this.radius() * 0.25, 0.01);
    this.frames = Object.values(this.robot.links).map((link) => {
      const axes = new THREE.AxesHelper(size);
      axes.material.depthTest = false;
      axes.renderOrder = 2;
      axes.visible = this.framesVisible;
      axes.userData.isFrame = true;
      link.add(axes);
      return axes;
    });
  }

  showFrames(visible) {
    this.framesVisible = visible;
    this.frames.forEach((axes) => { axes.visible = visible; });
    this.requestRender();
  }

  bounds() {
    const box = new THREE.Box3();
    if (!this.robot) return box;
    this.robot.updateMatrixWorld(true);
    this.robot.traverse((node) => {
      if (node.isMesh && !node.userData.isFrame) box.expandByObject(node);
    });
    if (box.isEmpty()) box.setFromCenterAndSize(new THREE.Vector3(), new THREE.Vector3(0.2, 0.2, 0.2));
    return box;
  }

  radius() {
    return Math.max(this.bounds().getBoundingSphere(new THREE.Sphere()).radius, 0.01);
  }

  placeGrid() {
    // The ground lies under the robot's lowest point (or at z = 0 if the robot is above it).
    const box = this.bounds();
    const size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.1);
    const step = 10 ** Math.floor(Math.log10(size / 2));
    const cells = Math.max(10, Math.ceil((size * 4) / step));
    this.grid.clear();
    const grid = new THREE.GridHelper(cells * step, cells, 0x8a9099, 0x4a5058);
    grid.rotation.x = Math.PI / 2;
    this.grid.add(grid);
    this.grid.position.set(0, 0, Math.min(0, box.min.z));
  }

  fit() {
    const sphere = this.bounds().getBoundingSphere(new THREE.Sphere());
    const distance = Math.max(sphere.radius, 0.01) / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2));
    const direction = new THREE.Vector3(1.0, 0.75, 0.6).normalize();
    this.controls.target.copy(sphere.center);
    this.camera.position.copy(sphere.center).addScaledVector(direction, distance * 1.05);
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.requestRender();
  }

  linkPosition(name) {
    const link = this.robot && this.robot.links[name];
    if (!link) return null;
    link.updateMatrixWorld(true);
    return link.getWorldPosition(new THREE.Vector3()).toArray();
  }

  meshCount(name) {
    // Meshes drawn for a link's visuals (not those of its child links, not its frame).
    const link = this.robot && this.robot.links[name];
    if (!link) return null;
    let found = 0;
    const visit = (node) => {
      if (node !== link && (node.isURDFLink || node.isURDFJoint)) return;
      if (node.isMesh && !node.userData.isFrame) found += 1;
      node.children.forEach(visit);
    };
    visit(link);
    return found;
  }

  linkMatrix(name) {
    const link = this.robot && this.robot.links[name];
    if (!link) return null;
    link.updateMatrixWorld(true);
    return link.matrixWorld.toArray();
  }

  cameraState() {
    return { position: this.camera.position.toArray(), target: this.controls.target.toArray() };
  }
}
