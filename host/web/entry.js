// Build-time entry (build.mjs): the parts of three.js the view page uses, as window.THREEBUNDLE.
export * as THREE from "three";
export { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
