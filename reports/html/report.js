// gaitsweep report: a search explored in the browser. GAITSWEEP holds the outcomes per gait, the rows (runs,
// or candidates over their replicates) and the best score over the search, per gait.
(function () {
  'use strict';
  const D = GAITSWEEP;
  const body = document.body;
  const app = document.getElementById('app');
  const colors = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f'];
  const colorOf = function (gait) { return colors[Math.max(0, D.gaits.indexOf(gait)) % colors.length]; };
  const fmt = function (v, digits) {
    if (v === null || v === undefined) return '–';
    if (typeof v !== 'number') return String(v);
    return Number.isInteger(v) ? String(v) : v.toFixed(digits === undefined ? 3 : digits);
  };
  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    if (text !== undefined) e.textContent = text;
    return e;
  }
  const SVG = 'http://www.w3.org/2000/svg';
  function svg(tag, attrs, text) {
    const e = document.createElementNS(SVG, tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function section(title) {
    app.appendChild(el('h2', {}, title));
    const s = el('section');
    app.appendChild(s);
    return s;
  }
  function legend(parent) {
    const l = el('div', {class: 'legend'});
    D.gaits.forEach(function (g) {
      const s = el('span');
      s.appendChild(el('i', {class: 'swatch', style: 'background:' + colorOf(g)}));
      s.appendChild(document.createTextNode(g));
      l.appendChild(s);
    });
    parent.appendChild(l);
  }
  // A numeric axis for a dimension: numbers as they are, names (choice fields) by their order of appearance.
  function axisOf(name) {
    const labels = [];
    D.rows.forEach(function (r) {
      const v = r.point[name];
      if (typeof v !== 'number' && v !== undefined && labels.indexOf(v) < 0) labels.push(v);
    });
    const value = function (r) {
      const v = r.point[name];
      return typeof v === 'number' ? v : (v === undefined ? null : labels.indexOf(v));
    };
    return {name: name, labels: labels, value: value};
  }
  function extent(values) {
    let lo = Infinity, hi = -Infinity;
    values.forEach(function (v) { if (v !== null && isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); } });
    if (!(hi > lo)) { lo = (isFinite(lo) ? lo : 0) - 1; hi = lo + 2; }
    const pad = 0.05 * (hi - lo);
    const r = [lo - pad, hi + pad];
    r.data = [lo, hi];  // ticks and labels show the data's own range
    return r;
  }

  const scoreName = D.replicated ? D.score + ' score over replicates' : 'objective (eq. 16-18)';
  app.appendChild(el('p', {class: 'meta'},
    D.total_rows + (D.replicated ? ' candidates' : ' runs') + ' over ' + D.gaits.length + ' gait(s); score: ' + scoreName +
    (D.rows.length < D.total_rows ? '; the page holds the best ' + D.rows.length : '')));

  // ---- outcomes per gait ----
  const outcomes = section('Outcomes per gait');
  const ot = el('table', {id: 'outcomes'});
  ot.appendChild(el('tr')).innerHTML = '<th class="text">gait</th><th>runs</th><th>finished</th><th>fallen</th><th>failed</th><th>best run</th>';
  D.outcomes.forEach(function (o) {
    const tr = el('tr');
    [o.gait, o.runs, o.finished, o.fallen, o.failed, fmt(o.best, 2)].forEach(function (v, i) {
      tr.appendChild(el('td', i === 0 ? {class: 'text'} : {}, String(v)));
    });
    ot.appendChild(tr);
  });
  outcomes.appendChild(ot);

  // ---- the validated answers: their claims, whether undecided, the bounds they lie on ----
  if (D.answers && D.answers.length) {
    const ans = section('The validated answers');
    const ul = el('ul', {id: 'answers'});
    D.answers.forEach(function (a) {
      const c = a.claim;
      let text = a.gait + ': ' + a.label + ', ' + fmt(c.mean, 1) + ' \u00b1 ' + fmt(c.std_error, 1) + ' on ' + c.runs +
        (c.from === 'holdout' ? ' hold-out' : ' fresh') + ' replicates; ' + a.verdict;
      if (a.undecided) text += '; undecided against ' + a.undecided;
      ul.appendChild(el('li', {}, text));
      a.bounds.forEach(function (b) { ul.appendChild(el('li', {class: 'bound'}, a.gait + ': ' + b)); });
    });
    ans.appendChild(ul);
  }

  // ---- sortable, filterable table ----
  const tableSection = section(D.replicated ? 'Candidates (mean ± s.e. over replicates)' : 'Runs');
  const filters = el('div', {class: 'filters'});
  const gaitFilter = el('select', {id: 'gait-filter'});
  gaitFilter.appendChild(el('option', {value: ''}, 'all gaits'));
  D.gaits.forEach(function (g) { gaitFilter.appendChild(el('option', {value: g}, g)); });
  const textFilter = el('input', {id: 'text-filter', type: 'search', placeholder: 'filter, e.g. g_c=0.05 or fallen'});
  const count = el('span', {id: 'row-count'});
  filters.appendChild(gaitFilter);
  filters.appendChild(textFilter);
  filters.appendChild(count);
  tableSection.appendChild(filters);
  const columns = [{key: 'gait', label: 'gait', text: true, get: function (r) { return r.gait; }},
                   {key: 'id', label: D.replicated ? 'candidate' : 'index', get: function (r) { return r.id; }}];
  D.dimensions.forEach(function (d) {
    columns.push({key: 'point.' + d, label: d, get: function (r) { return r.point[d]; }});
  });
  if (D.replicated) {
    columns.push({key: 'score', label: 'score', get: function (r) { return r.score; },
                  show: function (r) { return fmt(r.mean, 2) + ' ± ' + fmt(r.std_error, 2); }});
    columns.push({key: 'runs', label: 'runs', get: function (r) { return r.runs; }});
    columns.push({key: 'fall_rate', label: 'fell', get: function (r) { return r.fall_rate; },
                  show: function (r) { return r.fall_rate === null ? '–' : Math.round(100 * r.fall_rate) + ' %'; }});
  } else {
    columns.push({key: 'score', label: 'objective', get: function (r) { return r.score; },
                  show: function (r) { return fmt(r.score, 2); }});
    columns.push({key: 'status', label: 'outcome', text: true, get: function (r) { return r.status; }});
  }
  columns.push({key: 'v_base', label: 'v_base [m/s]', get: function (r) { return r.v_base; }});
  columns.push({key: 'cot', label: 'CoT', get: function (r) { return r.cot; }});
  const table = el('table', {id: 'rows'});
  const head = el('tr');
  columns.forEach(function (c) {
    const th = el('th', c.text ? {class: 'text'} : {}, c.label);
    th.dataset.key = c.key;
    head.appendChild(th);
  });
  const thead = el('thead');
  thead.appendChild(head);
  table.appendChild(thead);
  const tbody = el('tbody');
  table.appendChild(tbody);
  tableSection.appendChild(table);
  let sortKey = 'score', sortDir = -1;
  const rowText = function (r) {
    return [r.gait, r.status || ''].concat(D.dimensions.map(function (d) { return d + '=' + r.point[d]; })).join(' ');
  };
  function compare(a, b) {
    const c = columns.find(function (x) { return x.key === sortKey; });
    const va = c.get(a), vb = c.get(b);
    if (va === vb) return a.id - b.id;
    if (va === null || va === undefined) return 1;
    if (vb === null || vb === undefined) return -1;
    return (va < vb ? -1 : 1) * sortDir;
  }
  const shownLimit = 2000;
  function render() {
    const words = textFilter.value.trim().split(/\s+/).filter(function (w) { return w.length > 0; });
    const rows = D.rows.filter(function (r) {
      if (gaitFilter.value && r.gait !== gaitFilter.value) return false;
      const t = rowText(r);
      return words.every(function (w) { return t.indexOf(w) >= 0; });
    }).sort(compare);
    tbody.textContent = '';
    rows.slice(0, shownLimit).forEach(function (r) {
      const tr = el('tr');
      columns.forEach(function (c) {
        tr.appendChild(el('td', c.text ? {class: 'text'} : {}, c.show ? c.show(r) : fmt(c.get(r))));
      });
      tbody.appendChild(tr);
    });
    head.querySelectorAll('th').forEach(function (th) {
      th.className = (columns.find(function (c) { return c.key === th.dataset.key; }).text ? 'text ' : '') +
        (th.dataset.key === sortKey ? (sortDir > 0 ? 'sorted-asc' : 'sorted-desc') : '');
    });
    count.textContent = rows.length + ' of ' + D.rows.length + ' rows' + (rows.length > shownLimit ? ' (the first ' + shownLimit + ' shown)' : '');
    body.dataset.rows = String(Math.min(rows.length, shownLimit));
  }
  head.addEventListener('click', function (e) {
    const key = e.target.dataset && e.target.dataset.key;
    if (!key) return;
    if (key === sortKey) sortDir = -sortDir; else { sortKey = key; sortDir = key === 'score' ? -1 : 1; }
    render();
  });
  gaitFilter.addEventListener('change', render);
  textFilter.addEventListener('input', render);
  // report.html#gait=walk&filter=g_c=0.05&sort=v_base opens filtered and sorted (links, and the browser test).
  window.location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
    const at = kv.indexOf('=');
    if (at < 0) return;
    // A value that is no valid escape ("%" alone) is taken as written rather than stopping the page.
    const k = kv.slice(0, at), raw = kv.slice(at + 1);
    let v = raw;
    try { v = decodeURIComponent(raw); } catch (e) { v = raw; }
    if (k === 'gait') gaitFilter.value = v;
    if (k === 'filter') textFilter.value = v;
    if (k === 'sort' && columns.some(function (c) { return c.key === v; })) { sortKey = v; sortDir = v === 'score' ? -1 : 1; }
  });
  render();

  // ---- score against each dimension ----
  const W = 320, H = 220, M = {l: 48, r: 10, t: 10, b: 34};
  function frame(parent, xr, yr, xlabel, ylabel, xticks) {
    const s = svg('svg', {class: 'plot', width: W, height: H, viewBox: '0 0 ' + W + ' ' + H});
    const X = function (v) { return M.l + (W - M.l - M.r) * (v - xr[0]) / (xr[1] - xr[0]); };
    const Y = function (v) { return H - M.b - (H - M.t - M.b) * (v - yr[0]) / (yr[1] - yr[0]); };
    s.appendChild(svg('rect', {x: M.l, y: M.t, width: W - M.l - M.r, height: H - M.t - M.b, fill: 'none', stroke: '#bbb'}));
    s.appendChild(svg('text', {x: (W + M.l) / 2, y: H - 4, 'text-anchor': 'middle'}, xlabel));
    s.appendChild(svg('text', {x: 12, y: H / 2, transform: 'rotate(-90 12 ' + H / 2 + ')', 'text-anchor': 'middle'}, ylabel));
    const yd = yr.data || yr;
    [yd[0], (yd[0] + yd[1]) / 2, yd[1]].forEach(function (v) {
      s.appendChild(svg('text', {x: M.l - 4, y: Y(v) + 4, 'text-anchor': 'end'}, fmt(v, 1)));
    });
    const xd = xr.data || xr;
    (xticks || [xd[0], (xd[0] + xd[1]) / 2, xd[1]].map(function (v) { return [v, fmt(v, 3)]; })).forEach(function (t) {
      s.appendChild(svg('text', {x: X(t[0]), y: H - M.b + 14, 'text-anchor': 'middle'}, t[1]));
    });
    parent.appendChild(s);
    return {svg: s, X: X, Y: Y};
  }
  const scored = D.rows.filter(function (r) { return r.score !== null; });
  const yr = extent(scored.map(function (r) { return r.score; }));
  const scatter = section('Score against each dimension');
  legend(scatter);
  const plots = el('div', {class: 'plots', id: 'scatter'});
  scatter.appendChild(plots);
  let scatterPoints = 0;
  D.dimensions.forEach(function (d) {
    const a = axisOf(d);
    const xr = extent(scored.map(a.value));
    if (a.labels.length) { xr[0] = -0.5; xr[1] = a.labels.length - 0.5; }
    const ticks = a.labels.length ? a.labels.map(function (l, i) { return [i, l]; }) : null;
    const f = frame(plots, xr, yr, d, 'score', ticks);
    scored.forEach(function (r) {
      const x = a.value(r);
      if (x === null) return;
      const jitter = a.labels.length ? ((r.id * 0.618034) % 1 - 0.5) * 0.3 : 0;
      f.svg.appendChild(svg('circle', {cx: f.X(x + jitter), cy: f.Y(r.score), r: 2.5, fill: colorOf(r.gait), 'fill-opacity': 0.6}));
      ++scatterPoints;
    });
  });
  body.dataset.scatterPlots = String(D.dimensions.length);
  body.dataset.scatterPoints = String(scatterPoints);

  // ---- parallel coordinates of the best rows ----
  const top = scored.slice().sort(function (a, b) { return b.score - a.score; }).slice(0, 40);
  const pc = section('Parallel coordinates: the best ' + top.length + ' rows');
  legend(pc);
  const axes = D.dimensions.map(axisOf).concat([{name: 'score', labels: [], value: function (r) { return r.score; }}]);
  const PW = Math.max(480, 120 * axes.length), PH = 260;
  const ps = svg('svg', {class: 'plot', id: 'parallel', width: PW, height: PH, viewBox: '0 0 ' + PW + ' ' + PH});
  const ax = function (i) { return 50 + (PW - 100) * (axes.length > 1 ? i / (axes.length - 1) : 0.5); };
  const ranges = axes.map(function (a) {
    const r = extent(top.map(a.value));
    if (a.labels.length) { r[0] = -0.5; r[1] = a.labels.length - 0.5; }
    return r;
  });
  const py = function (i, v) { return PH - 30 - (PH - 50) * (v - ranges[i][0]) / (ranges[i][1] - ranges[i][0]); };
  let lines = 0;
  top.slice().reverse().forEach(function (r) {  // the best drawn last, on top
    const pts = axes.map(function (a, i) { const v = a.value(r); return v === null ? null : ax(i) + ',' + py(i, v); });
    if (pts.indexOf(null) >= 0) return;
    ps.appendChild(svg('polyline', {points: pts.join(' '), fill: 'none', stroke: colorOf(r.gait), 'stroke-opacity': 0.55}));
    ++lines;
  });
  axes.forEach(function (a, i) {
    ps.appendChild(svg('line', {x1: ax(i), x2: ax(i), y1: 20, y2: PH - 30, stroke: '#444'}));
    ps.appendChild(svg('text', {x: ax(i), y: PH - 12, 'text-anchor': 'middle'}, a.name));
    const lo = a.labels.length ? a.labels[0] : fmt(ranges[i].data[0], 3);
    const hi = a.labels.length ? a.labels[a.labels.length - 1] : fmt(ranges[i].data[1], 3);
    ps.appendChild(svg('text', {x: ax(i) + 4, y: PH - 32}, lo));
    ps.appendChild(svg('text', {x: ax(i) + 4, y: 16}, hi));
  });
  pc.appendChild(ps);
  body.dataset.parallelLines = String(lines);

  // ---- convergence: the best score so far over the search, per gait ----
  const conv = section('Best score over the search');
  legend(conv);
  let maxRun = 1;
  const allBest = [];
  D.convergence.forEach(function (c) { c.forEach(function (p) { maxRun = Math.max(maxRun, p[0]); allBest.push(p[1]); }); });
  const cf = frame(conv, [0, maxRun], extent(allBest), 'runs (in the order the search ran them)', 'best score');
  cf.svg.id = 'convergence';
  let series = 0;
  D.convergence.forEach(function (c, g) {
    if (!c.length) return;
    let d = '';
    c.forEach(function (p, i) {
      d += (i === 0 ? 'M' : 'H' + cf.X(p[0]) + ' V') + (i === 0 ? cf.X(p[0]) + ' ' + cf.Y(p[1]) : cf.Y(p[1])) + ' ';
    });
    cf.svg.appendChild(svg('path', {d: d, fill: 'none', stroke: colorOf(D.gaits[g]), 'stroke-width': 2}));
    ++series;
  });
  body.dataset.series = String(series);
  body.dataset.ready = 'true';
})();
