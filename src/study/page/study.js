// The iamatree rating page (docs/STUDY.md). Flow: consent -> practice trial (first visit only)
// -> one trial per stimulus in the participant's order -> thank you. Each answer is POSTed to
// /api/answer; on reload /api/progress tells where the participant left off. Nothing is fetched
// from outside the study folder.
'use strict';

(function () {
  const $ = (id) => document.getElementById(id);
  const state = { study: null, participant: '', order: [], next: 0, files: {}, trial: null };

  function setStatus(text) { $('status').textContent = text || ''; }

  function show(section) {
    for (const id of ['consent', 'trial', 'done']) $(id).hidden = id !== section;
  }

  async function getJson(url) {
    const r = await fetch(url, { cache: 'no-store' });
    const body = await r.json().catch(() => ({ error: 'bad reply from the server' }));
    if (!r.ok) throw new Error(body.error || ('HTTP ' + r.status));
    return body;
  }

  // One labelled radio group per Likert item: numbers 1..7 with the two anchors described.
  function buildLikert(item) {
    const fs = document.createElement('fieldset');
    fs.className = 'choices';
    fs.id = item.id + '-group';
    fs.disabled = true;
    const legend = document.createElement('legend');
    legend.textContent = item.question;
    fs.appendChild(legend);
    const anchors = document.createElement('div');
    anchors.className = 'anchors';
    anchors.id = item.id + '-anchors';
    anchors.innerHTML = '';
    const low = document.createElement('span');
    low.textContent = item.min + ' = ' + item.low_anchor;
    const high = document.createElement('span');
    high.textContent = item.max + ' = ' + item.high_anchor;
    anchors.append(low, high);
    fs.setAttribute('aria-describedby', anchors.id);
    const options = document.createElement('div');
    options.className = 'options';
    for (let v = item.min; v <= item.max; v++) {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'radio';
      input.name = item.id;
      input.value = String(v);
      input.id = item.id + '-' + v;
      let text = String(v);
      if (v === item.min) text += ' (' + item.low_anchor + ')';
      if (v === item.max) text += ' (' + item.high_anchor + ')';
      input.setAttribute('aria-label', item.id + ' ' + text);
      label.append(input, document.createTextNode(String(v)));
      options.appendChild(label);
    }
    fs.append(anchors, options);
    return fs;
  }

  function buildForm() {
    const likert = $('likert');
    likert.innerHTML = '';
    for (const item of state.study.ratings.likert) likert.appendChild(buildLikert(item));
    const adjectives = $('adjectives');
    adjectives.innerHTML = '';
    state.study.ratings.adjectives.forEach((adj, k) => {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'radio';
      input.name = 'adjective';
      input.value = adj;
      input.id = 'adjective-' + k;
      label.append(input, document.createTextNode(adj));
      adjectives.appendChild(label);
    });
  }

  function selected(name) {
    const el = document.querySelector('input[name="' + CSS.escape(name) + '"]:checked');
    return el ? el.value : null;
  }

  function complete() {
    if (!state.trial || !state.trial.ended) return false;
    for (const item of state.study.ratings.likert) if (selected(item.id) === null) return false;
    return selected('adjective') !== null;
  }

  function refreshNext() { $('next').disabled = !complete(); }

  function setRatingsEnabled(on) {
    for (const fs of document.querySelectorAll('#ratings fieldset')) fs.disabled = !on;
  }

  // A trial: practice (not stored) or the stimulus at state.next of the order.
  function startTrial(practice) {
    const total = state.order.length;
    const id = practice ? null : state.order[state.next];
    const file = practice ? state.study.practice.file : state.files[id];
    state.trial = { practice, id, index: state.next, ended: false, endedAt: 0 };
    $('trial-heading').textContent = practice
      ? 'Practice clip (not recorded)'
      : 'Clip ' + (state.next + 1) + ' of ' + total;
    $('progress').max = total;
    $('progress').value = state.next;
    $('progress-text').textContent = state.next + ' of ' + total + ' done';
    $('ratings').reset();
    setRatingsEnabled(false);
    $('next').disabled = true;
    $('play').textContent = 'Play the clip';
    const video = $('video');
    video.muted = true;
    video.src = file;
    video.load();
    show('trial');
    setStatus('');
    video.play().catch(() => setStatus('Press "Play the clip" to start.'));
  }

  async function submit(event) {
    event.preventDefault();
    if (!complete()) return;
    const t = state.trial;
    $('next').disabled = true;
    if (!t.practice) {
      const answer = {
        participant: state.participant,
        stimulus: t.id,
        trial: t.index,
        adjective: selected('adjective'),
        rt_ms: Math.round(performance.now() - t.endedAt),
      };
      for (const item of state.study.ratings.likert) answer[item.id] = Number(selected(item.id));
      try {
        const r = await fetch('api/answer', {
          method: 'POST',
          headers: { 'Content-Type': 'application/json' },
          body: JSON.stringify(answer),
        });
        const body = await r.json().catch(() => ({}));
        if (!r.ok) throw new Error(body.error || ('HTTP ' + r.status));
      } catch (e) {
        setStatus('Your answer could not be saved (' + e.message + '). Please press Next again.');
        $('next').disabled = false;
        return;
      }
      state.next += 1;
    }
    if (state.next >= state.order.length) {
      $('progress').value = state.order.length;
      show('done');
      return;
    }
    startTrial(false);
  }

  async function start() {
    state.participant = $('participant').value.trim();
    setStatus('');
    try {
      const p = await getJson('api/progress?participant=' + encodeURIComponent(state.participant));
      state.order = p.order;
      state.next = p.next_trial;
    } catch (e) {
      setStatus('Cannot start: ' + e.message);
      return;
    }
    buildForm();
    if (state.next >= state.order.length) { show('done'); return; }
    // The practice trial only on a first visit; a participant who resumes goes straight on.
    if (state.next === 0 && state.study.practice) startTrial(true);
    else startTrial(false);
  }

  async function init() {
    try {
      state.study = await getJson('study.json');
    } catch (e) {
      setStatus('The study could not be loaded: ' + e.message);
      return;
    }
    for (const s of state.study.stimuli) state.files[s.id] = s.file;
    document.title = state.study.title;
    $('title').textContent = state.study.title;
    $('consent-text').textContent = state.study.consent;
    const params = new URLSearchParams(location.search);
    $('participant').value = params.get('participant') || '';
    const ready = () => { $('start').disabled = !($('agree').checked && $('participant').value.trim()); };
    $('agree').addEventListener('change', ready);
    $('participant').addEventListener('input', ready);
    $('start').addEventListener('click', start);
    $('play').addEventListener('click', () => {
      $('video').currentTime = 0;
      $('video').play().catch((e) => setStatus('The clip cannot play: ' + e.message));
    });
    // The ratings open only once the clip has played to its end (the `ended` event).
    $('video').addEventListener('ended', () => {
      const t = state.trial;
      if (!t) return;
      if (!t.ended) { t.ended = true; t.endedAt = performance.now(); }
      setRatingsEnabled(true);
      $('play').textContent = 'Replay the clip';
      refreshNext();
    });
    $('video').addEventListener('error', () => setStatus('The clip could not be loaded.'));
    $('ratings').addEventListener('change', refreshNext);
    $('ratings').addEventListener('submit', submit);
    show('consent');
    document.body.dataset.ready = 'true';  // for scripted checks: the consent screen is live
  }

  init();
})();
