// The 3D view: the model lit and orbitable, a millimetre grid on the
// turntable plane, an axis triad, and a ring at each measurement level that
// can be hovered or clicked (the table row lights up). Renders on demand
// only, and disposes every geometry it replaces.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export interface ModelData {
  positions: Float32Array;
  indices: Uint32Array;
  normals: Float32Array;
  heightMm: number;
  levels: number[];
  outlines: [number, number][][];
}

const RING = 0x1f6fb2;
const RING_HI = 0xe8590c;
const MODEL = 0xd9c4a6;

export class ModelView {
  private renderer: THREE.WebGLRenderer;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(35, 1, 1, 10000);
  private controls: OrbitControls;
  private model: THREE.Mesh | null = null;
  private rings: THREE.Mesh[] = [];
  private grid: THREE.GridHelper | null = null;
  private raycaster = new THREE.Raycaster();
  private hovered: number | null = null;
  private selected: number | null = null;
  private frame = 0;

  /** A shift+click on the model: the height above the turntable it was clicked at (the reference level). */
  onHeight: ((heightMm: number) => void) | null = null;

  constructor(private container: HTMLElement, private onPick: (level: number | null, clicked: boolean) => void) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.renderer.setClearColor(0xf3f1ec);
    container.replaceChildren(this.renderer.domElement);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 1.6));
    const key = new THREE.DirectionalLight(0xffffff, 1.8);
    key.position.set(0.4, 0.6, 1);
    this.camera.add(key);
    this.scene.add(this.camera);
    this.scene.add(new THREE.AxesHelper(60));
    this.setGrid(400);
    this.camera.position.set(0, 250, 700);
    this.controls.target.set(0, 100, 0);
    this.controls.update();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    const el = this.renderer.domElement;
    el.addEventListener('pointermove', (e) => this.pick(e, false));
    el.addEventListener('click', (e) => this.pick(e, true));
    el.addEventListener('pointerleave', () => this.hover(null));
    container.addEventListener('keydown', (e) => this.key(e));
    this.warmUp();
  }

  /** Compile the shaders now, while the page is idle, not when the first model arrives. */
  private warmUp() {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), 3));
    g.setAttribute('normal', new THREE.BufferAttribute(new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]), 3));
    const a = new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: 0xd9c4a6, roughness: 0.75, metalness: 0 }));
    const b = new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color: RING }));
    this.scene.add(a, b);
    this.renderer.compile(this.scene, this.camera);
    this.renderer.render(this.scene, this.camera);
    this.scene.remove(a, b);
    g.dispose();
    (a.material as THREE.Material).dispose();
    (b.material as THREE.Material).dispose();
  }

  private setGrid(size: number) {
    if (this.grid) {
      this.scene.remove(this.grid);
      this.grid.geometry.dispose();
      (this.grid.material as THREE.Material).dispose();
    }
    this.grid = new THREE.GridHelper(size, size / 10, 0x8d99a6, 0xc9ced4);
    this.scene.add(this.grid);
  }

  private resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.renderer.render(this.scene, this.camera);
    });
  }

  private clearModel() {
    if (this.model) {
      this.scene.remove(this.model);
      this.model.geometry.dispose();
      (this.model.material as THREE.Material).dispose();
      this.model = null;
    }
    for (const r of this.rings) {
      this.scene.remove(r);
      r.geometry.dispose();
      (r.material as THREE.Material).dispose();
    }
    this.rings = [];
  }

  setModel(d: ModelData) {
    this.clearModel();
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(d.positions, 3));
    g.setAttribute('normal', new THREE.BufferAttribute(d.normals, 3));
    g.setIndex(new THREE.BufferAttribute(d.indices, 1));
    g.computeBoundingSphere();
    g.computeBoundingBox();
    this.model = new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: MODEL, roughness: 0.75, metalness: 0 }));
    this.scene.add(this.model);
    d.outlines.forEach((ol, i) => {
      if (ol.length < 3) return;
      const step = Math.max(1, Math.floor(ol.length / 160));
      const pts = ol.filter((_, k) => k % step === 0).map(([x, z]) => new THREE.Vector3(x, d.levels[i], z));
      const curve = new THREE.CatmullRomCurve3(pts, true);
      const ring = new THREE.Mesh(new THREE.TubeGeometry(curve, pts.length, 1.1, 6, true), new THREE.MeshBasicMaterial({ color: RING }));
      ring.userData.level = i;
      this.rings.push(ring);
      this.scene.add(ring);
    });
    const bb = g.boundingBox!;
    const r = Math.max(Math.abs(bb.min.x), Math.abs(bb.max.x), Math.abs(bb.min.z), Math.abs(bb.max.z), 20);
    this.setGrid(Math.ceil((r * 3) / 50) * 50);
    const h = Math.max(d.heightMm, 20);
    this.controls.target.set(0, h / 2, 0);
    const dist = Math.max(h, 2 * r) * 2.4;
    this.camera.position.set(dist * 0.35, h / 2 + dist * 0.35, dist * 0.87);
    this.camera.near = dist / 100;
    this.camera.far = dist * 20;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.hovered = this.selected = null;
    this.render();
  }

  /**
   * Colour the model per vertex (r g b, 0-1, one per vertex of the model
   * last set: the comparison's map), or back to its plain colour (null).
   */
  setColours(colours: Float32Array | null) {
    if (!this.model) return;
    const g = this.model.geometry;
    const m = this.model.material as THREE.MeshStandardMaterial;
    if (colours && colours.length === g.getAttribute('position').count * 3) {
      // The page's colours are sRGB (as the legend's CSS); the renderer works in linear light.
      const linear = new Float32Array(colours.length);
      const c = new THREE.Color();
      for (let i = 0; i < colours.length; i += 3) {
        c.setRGB(colours[i], colours[i + 1], colours[i + 2], THREE.SRGBColorSpace);
        linear[i] = c.r;
        linear[i + 1] = c.g;
        linear[i + 2] = c.b;
      }
      g.setAttribute('color', new THREE.BufferAttribute(linear, 3));
      m.vertexColors = true;
      m.color.setHex(0xffffff);
    } else {
      g.deleteAttribute('color');
      m.vertexColors = false;
      m.color.setHex(MODEL);
    }
    // Another shader (with or without vertex colours).
    m.needsUpdate = true;
    this.render();
  }

  clear() {
    this.clearModel();
    this.render();
  }

  /**
   * Pictures of the model from the front, the side and above at an angle
   * (PNG data URLs, for the printed report), drawn now in this canvas; the
   * view as the user left it is restored.
   */
  snapshots(): string[] {
    if (!this.model) return [];
    const bb = this.model.geometry.boundingBox!;
    const h = Math.max(bb.max.y, 20);
    const r = Math.max(Math.abs(bb.min.x), Math.abs(bb.max.x), Math.abs(bb.min.z), Math.abs(bb.max.z), 20);
    const dist = Math.max(h, 2 * r) * 2.4;
    const saved = { position: this.camera.position.clone(), target: this.controls.target.clone() };
    const views = [
      new THREE.Vector3(0, h / 2, dist),
      new THREE.Vector3(dist, h / 2, 0),
      new THREE.Vector3(dist * 0.5, h / 2 + dist * 0.7, dist * 0.5),
    ];
    const out: string[] = [];
    for (const v of views) {
      this.camera.position.copy(v);
      this.camera.lookAt(0, h / 2, 0);
      this.renderer.render(this.scene, this.camera);
      out.push(this.renderer.domElement.toDataURL('image/png'));
    }
    this.camera.position.copy(saved.position);
    this.controls.target.copy(saved.target);
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
    return out;
  }

  private paint() {
    for (const r of this.rings) {
      const i = r.userData.level as number;
      (r.material as THREE.MeshBasicMaterial).color.setHex(i === this.hovered || i === this.selected ? RING_HI : RING);
    }
    this.render();
  }

  /** Light up a ring (from the table). */
  highlight(level: number | null) {
    this.selected = level;
    this.paint();
  }

  private hover(level: number | null) {
    if (level === this.hovered) return;
    this.hovered = level;
    this.paint();
    this.onPick(level, false);
  }

  private pick(e: PointerEvent | MouseEvent, clicked: boolean) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const p = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
    this.raycaster.setFromCamera(p, this.camera);
    if (clicked && e.shiftKey && this.model && this.onHeight) {
      const onModel = this.raycaster.intersectObject(this.model, false)[0];
      if (onModel) this.onHeight(onModel.point.y);
      return;
    }
    if (!this.rings.length) return;
    const hit = this.raycaster.intersectObjects(this.rings, false)[0];
    const level = hit ? (hit.object.userData.level as number) : null;
    if (clicked) {
      if (level !== null) {
        this.selected = level;
        this.paint();
        this.onPick(level, true);
      }
    } else this.hover(level);
  }

  /** Where the camera is and what it looks at, in mm (a test hook: the keys move it). */
  cameraState(): { position: number[]; target: number[]; distance: number } {
    return { position: this.camera.position.toArray(), target: this.controls.target.toArray(), distance: this.camera.position.distanceTo(this.controls.target) };
  }

  /** The keyboard: arrows turn the model (left-right about the axis, up-down over it), + and - zoom. */
  private key(e: KeyboardEvent) {
    // Ctrl with + or - is the browser's own zoom.
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = this.controls.target;
    const off = this.camera.position.clone().sub(t);
    const sph = new THREE.Spherical().setFromVector3(off);
    const step = Math.PI / 18;
    if (e.key === 'ArrowLeft') sph.theta -= step;
    else if (e.key === 'ArrowRight') sph.theta += step;
    else if (e.key === 'ArrowUp') sph.phi = Math.max(0.05, sph.phi - step);
    else if (e.key === 'ArrowDown') sph.phi = Math.min(Math.PI - 0.05, sph.phi + step);
    else if (e.key === '+' || e.key === '=') sph.radius *= 0.85;
    else if (e.key === '-') sph.radius /= 0.85;
    else return;
    e.preventDefault();
    this.camera.position.copy(t).add(new THREE.Vector3().setFromSpherical(sph));
    this.controls.update();
  }
}
