// The baseline of `npm run bench`: a bare three.js page, one mesh and OrbitControls, drawn on demand.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const container = document.getElementById('view')!;
const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setSize(container.clientWidth, container.clientHeight);
container.append(renderer.domElement);
const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2));
scene.add(new THREE.Mesh(new THREE.BoxGeometry(1.5, 0.5, 1), new THREE.MeshStandardMaterial({ color: 0xdfe3ea })));
const camera = new THREE.PerspectiveCamera(40, container.clientWidth / container.clientHeight, 0.1, 100);
camera.position.set(3.2, 2.4, 4.2);
const controls = new OrbitControls(camera, renderer.domElement);
let first = true;
const draw = () => {
  renderer.render(scene, camera);
  if (first) performance.mark('first-frame');
  first = false;
};
controls.addEventListener('change', () => requestAnimationFrame(draw));
draw();

// Play: the baseline of the Play rows, the mesh turned and drawn once per frame for 2.5 s.
const play = document.getElementById('play')!;
play.addEventListener('click', () => {
  play.textContent = 'Stop';
  const start = performance.now();
  const spin = (now: number) => {
    const t = Math.min(1, (now - start) / 2500);
    scene.children[1]!.rotation.y = t * Math.PI;
    renderer.render(scene, camera);
    if (t < 1) requestAnimationFrame(spin);
    else play.textContent = 'Play';
  };
  requestAnimationFrame(spin);
});
