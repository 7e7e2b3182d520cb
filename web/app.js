// The page of `foldkit serve` (docs/serve.md): open a model, see it in 3D, get its net through
// the JSON API, watch the job's progress (server-sent events), see the sheets, fold the net
// with a slider, download everything; and a kit tab for several models at once.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const $ = (id) => document.getElementById(id);
const models = [];          // every model opened this session: {id, name, info}
let current = null;         // the model on the first tab
let netJob = null, kitJob = null;

// ---------- errors in words, next to what caused them ----------
function showError(element, message) {
  element.textContent = message || '';
  element.hidden = !message;
}

async function api(method, url, body, contentType) {
  let response;
  try {
    response = await fetch(url, { method, body, headers: contentType ? { 'Content-Type': contentType } : {} });
  } catch (e) {
    throw new Error('The foldkit server does not answer (is `foldkit serve` still running?)');
  }
  let json = null;
  try { json = await response.json(); } catch (e) { /* not JSON */ }
  if (!response.ok) throw new Error((json && json.error) || `The server answered ${response.status}`);
  return json;
}

// ---------- the 3D view ----------
const view = (() => {
  const container = $('viewer');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setClearColor(0xfafafa);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(1, 2, 1.5);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1e6);
  camera.position.set(0, 0, 5);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;
  controls.listenToKeyEvents(container);  // arrow keys pan when the view has focus
  let object = null, mixer = null, duration = 0;

  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);
  const resize = () => {
    const w = container.clientWidth || 300, h = container.clientHeight || 300;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  };
  new ResizeObserver(resize).observe(container);

  function show(obj, keepCamera, frame) {
    if (object) scene.remove(object);
    object = obj;
    scene.add(obj);
    obj.updateMatrixWorld(true);
    if (!keepCamera) {
      const box = frame || new THREE.Box3().setFromObject(obj);
      const size = box.getSize(new THREE.Vector3()).length() || 1;
      const center = box.getCenter(new THREE.Vector3());
      controls.target.copy(center);
      camera.position.copy(center).add(new THREE.Vector3(0.35, 0.45, 1).normalize().multiplyScalar(size * 1.3));
      camera.near = size / 1000;
      camera.far = size * 100;
      camera.updateProjectionMatrix();
      controls.update();
    }
    resize();
  }

  function showMesh(mesh) {
    let geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(mesh.positions, 3));
    geometry.setIndex(mesh.indices);
    geometry = geometry.toNonIndexed();  // flat faces, as the paper will be
    const material = new THREE.MeshStandardMaterial({ color: 0xe9dcc0, flatShading: true, roughness: 0.9, side: THREE.DoubleSide });
    if (mesh.colors) {
      const colors = [];
      for (let f = 0; f < mesh.indices.length / 3; ++f)
        for (let k = 0; k < 3; ++k) colors.push(mesh.colors[3 * f], mesh.colors[3 * f + 1], mesh.colors[3 * f + 2]);
      geometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
      material.vertexColors = true;
      material.color.set(0xffffff);
    }
    geometry.computeVertexNormals();
    mixer = null;
    show(new THREE.Mesh(geometry, material));
  }

  // The net's glTF animation (one node per face, keyframes from flat t = 0 to folded t = 1).
  function showFolding(url, t) {
    return new Promise((resolve, reject) => {
      new GLTFLoader().load(url, (gltf) => {
        gltf.scene.traverse((n) => {
          if (n.isMesh) {
            n.material = new THREE.MeshStandardMaterial({ color: 0xe9dcc0, flatShading: true, roughness: 0.9, side: THREE.DoubleSide });
            const edges = new THREE.LineSegments(new THREE.EdgesGeometry(n.geometry), new THREE.LineBasicMaterial({ color: 0x555555 }));
            n.add(edges);
          }
        });
        mixer = new THREE.AnimationMixer(gltf.scene);
        duration = 0;
        for (const clip of gltf.animations) {
          const action = mixer.clipAction(clip);
          action.setLoop(THREE.LoopOnce);  // t = 1 stays folded instead of wrapping to flat
          action.clampWhenFinished = true;
          action.play();
          duration = Math.max(duration, clip.duration);
        }
        // The camera frames the folded model with room around it for the unfolding flaps.
        mixer.setTime(duration * 0.9999);
        gltf.scene.updateMatrixWorld(true);
        const box = new THREE.Box3().setFromObject(gltf.scene);
        box.expandByScalar(box.getSize(new THREE.Vector3()).length() * 0.3);
        show(gltf.scene, false, box);
        setT(t);
        resolve();
      }, undefined, (e) => reject(new Error('The folding animation could not be loaded: ' + (e.message || e))));
    });
  }

  function setT(t) {
    if (!mixer) return;
    mixer.setTime(Math.min(Math.max(t, 0), 1) * duration * 0.9999);
    render();
  }

  // For the browser test: how many pixels differ from the background, and a cheap hash.
  function pixelStats() {
    render();
    const c = renderer.domElement, w = 160, h = Math.max(1, Math.round(160 * c.height / c.width));
    const tmp = document.createElement('canvas');
    tmp.width = w; tmp.height = h;
    const g = tmp.getContext('2d');
    g.drawImage(c, 0, 0, w, h);
    const d = g.getImageData(0, 0, w, h).data;
    let drawn = 0, hash = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - 250) + Math.abs(d[i + 1] - 250) + Math.abs(d[i + 2] - 250) > 24) ++drawn;
      hash = (hash * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) >>> 0;
    }
    return { drawn, total: w * h, hash };
  }
  return { showMesh, showFolding, setT, pixelStats };
})();
window.foldkit = { pixelStats: view.pixelStats };

// ---------- options from the server ----------
async function loadOptions() {
  try {
    const o = await api('GET', '/api/options');
    for (const [selectId, values, chosen] of [['opt-paper', o.papers, 'a4'], ['kit-paper', o.papers, 'a4'],
      ['opt-material', o.materials, 'card-160gsm'], ['kit-material', o.materials, 'card-160gsm']]) {
      const s = $(selectId);
      s.innerHTML = '';
      for (const v of values) s.add(new Option(v, v, v === chosen, v === chosen));
    }
    $('opt-time').max = o.job_time_limit;
    $('opt-time').value = Math.min(60, o.job_time_limit);
  } catch (e) {
    showError($('open-error'), e.message);
  }
}

// ---------- opening a model ----------
const fmt = (x, d = 1) => Number(x).toFixed(d);
function describe(info) {
  const rows = [
    ['File', info.file],
    ['Faces', `${info.faces} (${info.vertices} vertices)`],
    ['Size', info.bbox_size_mm.map((v) => fmt(v)).join(' × ') + ' mm'],
    ['Parts', String(info.parts.length)],
    ['Closed', info.closed ? 'yes' : `no — ${info.boundary_edges} boundary edges, ${info.non_manifold_edges} non-manifold edges`],
    ['Self-intersections', info.self_intersections ? `${info.self_intersections} crossing face pairs` : 'none'],
    ['Folding', info.folding],
  ];
  const dl = $('info');
  dl.innerHTML = '';
  for (const [k, v] of rows) {
    const dt = document.createElement('dt'); dt.textContent = k;
    const dd = document.createElement('dd'); dd.textContent = v;
    dl.append(dt, dd);
  }
  dl.hidden = false;
  const part = $('opt-part');
  part.innerHTML = '';
  part.add(new Option('default (' + (info.parts.length > 1 ? 'see Folding' : 'the model') + ')', ''));
  if (info.parts.length > 1) {
    part.add(new Option('all parts', 'all'));
    part.add(new Option('the largest part', 'largest'));
    for (const p of info.parts.slice(0, 200)) part.add(new Option(`${p.index}: ${p.name || 'part'} (${p.faces} faces)`, String(p.index)));
  }
}

async function uploadModel(file, errorElement) {
  showError(errorElement, '');
  const limit = 64 * 1024 * 1024;
  if (file.size > limit * 4) throw new Error(`${file.name} is too large to upload`);
  const answer = await api('POST', '/api/models?name=' + encodeURIComponent(file.name), file, 'application/octet-stream');
  const model = { id: answer.id, name: answer.name, file: file.name, info: answer.info };
  models.push(model);
  renderKitModels();
  return model;
}

async function openModel(file) {
  $('open-status').textContent = `Reading ${file.name} …`;
  $('make').disabled = true;
  try {
    const model = await uploadModel(file, $('open-error'));
    current = model;
    describe(model.info);
    $('open-status').textContent = `${file.name} is open.`;
    const mesh = await api('GET', `/api/models/${model.id}/mesh`);
    view.showMesh(mesh);
    $('fold-box').hidden = true;
    $('make').disabled = false;
  } catch (e) {
    $('open-status').textContent = '';
    showError($('open-error'), e.message);
  }
}

$('file').addEventListener('change', (e) => { if (e.target.files[0]) openModel(e.target.files[0]); e.target.value = ''; });
const drop = $('drop');
drop.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
drop.addEventListener('dragleave', () => drop.classList.remove('over'));
drop.addEventListener('drop', (e) => {
  e.preventDefault();
  drop.classList.remove('over');
  const f = e.dataTransfer.files[0];
  if (f) openModel(f);
});

// ---------- jobs: progress by server-sent events (polling when those fail) ----------
function follow(id, onStatus) {
  return new Promise((resolve) => {
    let finished = false, polling = null;
    const handle = (s) => {
      if (finished) return;
      onStatus(s);
      if (['done', 'failed', 'cancelled'].includes(s.state)) {
        finished = true;
        if (polling) clearInterval(polling);
        source.close();
        resolve(s);
      }
    };
    const source = new EventSource(`/api/jobs/${id}/events`);
    source.onmessage = (e) => handle(JSON.parse(e.data));
    source.onerror = () => {
      source.close();
      if (!finished && !polling)
        polling = setInterval(async () => { try { handle(await api('GET', `/api/jobs/${id}`)); } catch (e) { /* retry */ } }, 500);
    };
  });
}

const fileUrl = (job, name, download) => `/api/jobs/${job}/files/${encodeURIComponent(name)}${download ? '?download=1' : ''}`;
function describeFile(name) {
  if (name === 'kit.pdf') return 'kit.pdf (cover, sheets, storyboards, teacher\u2019s page)';
  if (name === 'kit.zip') return 'kit.zip (the whole kit folder)';
  if (name.endsWith('.net.json')) return name + ' (net)';
  if (name.endsWith('.layout.json')) return name + ' (layout)';
  if (name.endsWith('.pdf')) return name + ' (sheets)';
  if (name.endsWith('.gpgl')) return name + ' (Silhouette)';
  if (name.endsWith('.hpgl')) return name + ' (HPGL plotter)';
  if (name.endsWith('.fold')) return name + ' (FOLD crease pattern)';
  if (name.endsWith('.gltf')) return name + ' (glTF folding animation)';
  if (name.endsWith('-storyboard.svg')) return name + ' (how it folds)';
  if (name.endsWith('.svg')) return name + ' (sheet)';
  return name;
}
function listDownloads(list, job, files) {
  list.innerHTML = '';
  for (const name of files) {
    const li = document.createElement('li');
    const a = document.createElement('a');
    a.href = fileUrl(job, name, true);
    a.download = name;
    a.textContent = describeFile(name);
    li.append(a);
    list.append(li);
  }
}

const verdictWords = {
  free: 'certified collision-free', collides: 'collides', unknown: 'not proven either way', not_checked: 'not checked',
};
function showNetResult(s, model) {
  const name = (s.models[0] && s.models[0].name) || model.name;
  const v = s.verdict || {};
  const linear = (v.linear && v.linear.status) || 'not_checked', uniform = (v.uniform && v.uniform.status) || 'not_checked';
  const m = s.models[0] || {};
  const verdict = $('verdict');
  const searched = $('opt-path').value === 'uniform' ? uniform : linear;  // the path the net was searched for
  verdict.className = 'verdict ' + (searched === 'free' ? 'free' : 'collides');
  verdict.textContent = `Linear folding path: ${verdictWords[linear] || linear}; uniform path: ${verdictWords[uniform] || uniform}.` +
    (m.pages ? ` ${m.pages} page(s), ${m.pieces} piece(s), ${m.faces} faces.` : '');
  const sheets = $('sheets');
  sheets.innerHTML = '';
  // Page 1 is NAME.svg, page N is NAME-N.svg (render_layout's names).
  const pageOf = (f) => (f === `${name}.svg` ? 1 : Number(f.slice(name.length + 1, -4)));
  const pages = s.files.filter((f) => f.startsWith(name) && f.endsWith('.svg') && pageOf(f) >= 1)
    .sort((a, b) => pageOf(a) - pageOf(b));
  pages.forEach((f, i) => {
    const fig = document.createElement('figure');
    const img = document.createElement('img');
    img.src = fileUrl(s.id, f);
    img.alt = `Sheet ${i + 1} of the net of ${name}`;
    const cap = document.createElement('figcaption');
    cap.textContent = `Sheet ${i + 1} (${f})`;
    fig.append(img, cap);
    sheets.append(fig);
  });
  const story = `${name}-storyboard.svg`;
  if (s.files.includes(story)) {
    const fig = document.createElement('figure');
    const img = document.createElement('img');
    img.src = fileUrl(s.id, story);
    img.alt = `Storyboard: ${name} folding from flat to folded`;
    const cap = document.createElement('figcaption');
    cap.textContent = 'How it folds (storyboard)';
    fig.append(img, cap);
    sheets.append(fig);
  }
  listDownloads($('downloads'), s.id, s.files);
  offerPlotter(s.id, m.pages || pages.length);
  $('results').hidden = false;
  if (s.files.includes(`${name}.gltf`)) {
    view.showFolding(fileUrl(s.id, `${name}.gltf`), Number($('fold').value))
      .then(() => { $('fold-box').hidden = false; })
      .catch((e) => showError($('options-error'), e.message));
  }
}

$('options').addEventListener('submit', async (e) => {
  e.preventDefault();
  if (!current) return;
  showError($('options-error'), '');
  const request = {
    model: current.id,
    faces: Number($('opt-faces').value),
    height_mm: Number($('opt-height').value),
    paper: $('opt-paper').value,
    material: $('opt-material').value,
    path: $('opt-path').value,
    time_limit: Number($('opt-time').value),
  };
  if ($('opt-part').value) request.part = $('opt-part').value;
  $('make').disabled = true;
  try {
    netJob = (await api('POST', '/api/jobs', JSON.stringify(request), 'application/json')).id;
  } catch (err) {
    showError($('options-error'), err.message);
    $('make').disabled = false;
    return;
  }
  const model = current;
  $('cancel').hidden = false;
  $('progress-box').hidden = false;
  $('results').hidden = true;
  const s = await follow(netJob, (st) => {
    $('progress').value = st.progress;
    $('progress-text').textContent = st.state === 'queued' ? 'Waiting for a free worker …' : st.message;
  });
  $('cancel').hidden = true;
  $('make').disabled = false;
  if (s.state === 'done') {
    $('progress-text').textContent = 'Done. ' + (s.message !== 'done' ? s.message : '');
    showNetResult(s, model);
  } else if (s.state === 'cancelled') {
    $('progress-text').textContent = 'Cancelled.';
  } else {
    $('progress-text').textContent = '';
    showError($('options-error'), 'No net: ' + (s.error || s.message));
  }
});
$('cancel').addEventListener('click', async () => {
  if (!netJob) return;
  try { await api('DELETE', `/api/jobs/${netJob}`); } catch (e) { showError($('options-error'), e.message); }
});
$('fold').addEventListener('input', (e) => {
  const t = Number(e.target.value);
  $('fold-value').textContent = `t = ${t.toFixed(2)}`;
  view.setT(t);
});

// ---------- send to plotter: the USB plotters `foldkit plotters` finds, and the mock ----------
let cutJob = null;
async function loadPlotters() {
  showError($('plotter-error'), '');
  try {
    const p = await api('GET', '/api/plotters');
    const s = $('plotter-device');
    s.innerHTML = '';
    for (const d of p.devices) s.add(new Option(d.name, d.id));
    $('plotter-note').textContent = (p.devices.length > 1 ? '' : 'No USB plotter found; the mock tries the job without a machine. ') +
      (p.usb_error ? 'USB: ' + p.usb_error : '');
  } catch (e) {
    showError($('plotter-error'), e.message);
  }
}
function offerPlotter(job, pages) {
  const s = $('plotter-page');
  s.innerHTML = '';
  for (let i = 1; i <= Math.max(1, pages); ++i) s.add(new Option(`page ${i}`, String(i)));
  $('plotter-form').dataset.job = job;
  $('plotter-progress-box').hidden = true;
  loadPlotters();
}
$('plotter-refresh').addEventListener('click', loadPlotters);
$('plotter-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  showError($('plotter-error'), '');
  const request = { kind: 'cut', job: $('plotter-form').dataset.job, page: Number($('plotter-page').value),
    plotter: $('plotter-device').value, material: $('opt-material').value };
  $('plotter-cut').disabled = true;
  try {
    cutJob = (await api('POST', '/api/jobs', JSON.stringify(request), 'application/json')).id;
  } catch (err) {
    showError($('plotter-error'), err.message);
    $('plotter-cut').disabled = false;
    return;
  }
  $('plotter-cancel').hidden = false;
  $('plotter-progress-box').hidden = false;
  const s = await follow(cutJob, (st) => {
    $('plotter-progress').value = st.progress;
    $('plotter-progress-text').textContent = st.state === 'queued' ? 'Waiting for a free worker …' : st.message;
  });
  $('plotter-cancel').hidden = true;
  $('plotter-cut').disabled = false;
  if (s.state === 'failed') {
    $('plotter-progress-text').textContent = '';
    showError($('plotter-error'), 'Not cut: ' + s.error);
  } else {
    $('plotter-progress-text').textContent = s.message;
  }
});
$('plotter-cancel').addEventListener('click', async () => {
  if (cutJob) try { await api('DELETE', `/api/jobs/${cutJob}`); } catch (e) { showError($('plotter-error'), e.message); }
});

// ---------- tabs (arrow keys move between them) ----------
const tabs = [$('tab-net'), $('tab-kit')];
function selectTab(tab) {
  for (const t of tabs) {
    const on = t === tab;
    t.setAttribute('aria-selected', String(on));
    t.tabIndex = on ? 0 : -1;
    $(t.getAttribute('aria-controls')).hidden = !on;
  }
  tab.focus();
}
tabs.forEach((t, i) => {
  t.addEventListener('click', () => selectTab(t));
  t.addEventListener('keydown', (e) => {
    if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') selectTab(tabs[(i + (e.key === 'ArrowRight' ? 1 : tabs.length - 1)) % tabs.length]);
  });
});

// ---------- the kit tab ----------
function renderKitModels() {
  const ul = $('kit-models');
  ul.innerHTML = '';
  if (!models.length) { ul.innerHTML = '<li class="status">No models yet.</li>'; return; }
  for (const m of models) {
    const li = document.createElement('li');
    li.innerHTML = `<label><input type="checkbox" checked data-model="${m.id}"> ${m.file}</label>` +
      `<label>height (mm) <input type="number" min="5" max="3000" value="100" data-height="${m.id}"></label>` +
      `<label>faces <input type="number" min="4" max="5000" value="200" data-faces="${m.id}"></label>`;
    ul.append(li);
  }
}
$('kit-file').addEventListener('change', async (e) => {
  const f = e.target.files[0];
  e.target.value = '';
  if (!f) return;
  try { await uploadModel(f, $('kit-file-error')); } catch (err) { showError($('kit-file-error'), err.message); }
});
$('kit-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  showError($('kit-error'), '');
  const chosen = models.filter((m) => document.querySelector(`[data-model="${m.id}"]`)?.checked);
  if (!chosen.length) { showError($('kit-error'), 'Open at least one model for the kit.'); return; }
  const request = {
    kind: 'kit', title: $('kit-title-input').value, audience: $('kit-audience').value,
    copies: Number($('kit-copies').value), paper: $('kit-paper').value, material: $('kit-material').value,
    models: chosen.map((m) => ({ model: m.id, height_mm: Number(document.querySelector(`[data-height="${m.id}"]`).value),
      faces: Number(document.querySelector(`[data-faces="${m.id}"]`).value) })),
  };
  $('kit-make').disabled = true;
  try {
    kitJob = (await api('POST', '/api/jobs', JSON.stringify(request), 'application/json')).id;
  } catch (err) {
    showError($('kit-error'), err.message);
    $('kit-make').disabled = false;
    return;
  }
  $('kit-cancel').hidden = false;
  $('kit-progress-box').hidden = false;
  $('kit-results').hidden = true;
  const s = await follow(kitJob, (st) => {
    $('kit-progress').value = st.progress;
    $('kit-progress-text').textContent = st.state === 'queued' ? 'Waiting for a free worker …' : st.message;
  });
  $('kit-cancel').hidden = true;
  $('kit-make').disabled = false;
  if (s.state === 'done') {
    $('kit-progress-text').textContent = s.message === 'done' ? 'Done.' : s.message;
    const first = ['kit.pdf', 'kit.zip', 'report.json'];
    listDownloads($('kit-downloads'), s.id, first.filter((f) => s.files.includes(f)).concat(s.files.filter((f) => !first.includes(f))));
    $('kit-results').hidden = false;
  } else if (s.state === 'cancelled') {
    $('kit-progress-text').textContent = 'Cancelled.';
  } else {
    $('kit-progress-text').textContent = '';
    showError($('kit-error'), 'No kit: ' + (s.error || s.message));
  }
});
$('kit-cancel').addEventListener('click', async () => {
  if (kitJob) try { await api('DELETE', `/api/jobs/${kitJob}`); } catch (e) { showError($('kit-error'), e.message); }
});

loadOptions();
document.body.dataset.ready = 'true';
