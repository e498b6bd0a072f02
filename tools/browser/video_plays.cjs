// Plays a video in headless Chromium (Debian's /usr/bin/chromium, or $RAYSET_CHROMIUM) and prints
// as JSON what the page saw:
//   node video_plays.cjs VIDEO.mp4 X,Y,W,H T1 T2 ...
// → {"error": null | "MEDIA_ERR_…: message", "readyState", "videoWidth", "videoHeight", "duration",
//    "ended": whether playing from the start reached the end, "means": [[r, g, b] of the
//    rectangle X,Y,W,H of the frame shown at each time Ti, in seconds]}.
// The page and the video are served from one made-up origin by request interception, so the
// frames can be read back from a canvas; nothing goes to the network.
'use strict';
const fs = require('fs');
const { chromium } = require('playwright-core');

const kOrigin = 'http://rayset.invalid';

async function main() {
  const [video, rect, ...times] = process.argv.slice(2);
  if (!video || !rect) throw new Error('usage: node video_plays.cjs VIDEO X,Y,W,H [TIME ...]');
  const VideoResponse = VideoResponseFor(fs.readFileSync(video));
  const browser = await chromium.launch({
    executablePath: process.env.RAYSET_CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--autoplay-policy=no-user-gesture-required'],
  });
  try {
    const page = await browser.newPage();
    await page.route(`${kOrigin}/**`, (route) => {
      if (route.request().url().endsWith('/video.mp4')) return route.fulfill(VideoResponse(route));
      return route.fulfill({ status: 200, contentType: 'text/html', body: '<!doctype html><body>' });
    });
    await page.goto(`${kOrigin}/index.html`);
    const seen = await page.evaluate(watch, {
      rect: rect.split(',').map(Number),
      times: times.map(Number),
    });
    process.stdout.write(JSON.stringify(seen) + '\n');
  } finally {
    await browser.close();
  }
}

// Answers byte-range requests as a web server does: a video that comes whole, without them,
// cannot be seeked.
function VideoResponseFor(body) {
  return (route) => {
    const range = /bytes=(\d+)-(\d*)/.exec(route.request().headers()['range'] || '');
    const headers = { 'Accept-Ranges': 'bytes' };
    if (!range) return { status: 200, contentType: 'video/mp4', headers, body };
    const first = Number(range[1]);
    const last = Math.min(range[2] ? Number(range[2]) : body.length - 1, body.length - 1);
    headers['Content-Range'] = `bytes ${first}-${last}/${body.length}`;
    return { status: 206, contentType: 'video/mp4', headers, body: body.subarray(first, last + 1) };
  };
}

// Runs in the page.
async function watch({ rect, times }) {
  const video = document.createElement('video');
  video.muted = true;
  video.preload = 'auto';
  document.body.appendChild(video);
  const kErrors = ['', 'MEDIA_ERR_ABORTED', 'MEDIA_ERR_NETWORK', 'MEDIA_ERR_DECODE',
                   'MEDIA_ERR_SRC_NOT_SUPPORTED'];
  const describe = () => ({
    error: video.error ? `${kErrors[video.error.code]}: ${video.error.message}` : null,
    readyState: video.readyState,
    videoWidth: video.videoWidth,
    videoHeight: video.videoHeight,
    duration: video.duration,
  });
  const next = (event, seconds = 20) => new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no ${event} in ${seconds} s`)), seconds * 1000);
    video.addEventListener(event, () => { clearTimeout(timer); resolve(); }, { once: true });
    video.addEventListener('error', () => { clearTimeout(timer); reject(new Error('error')); },
                           { once: true });
  });
  try {
    const loaded = next('loadeddata');
    video.src = '/video.mp4';
    await loaded;
  } catch (e) {
    return { ...describe(), ended: false, means: [], failure: e.message };
  }
  const canvas = document.createElement('canvas');
  canvas.width = video.videoWidth;
  canvas.height = video.videoHeight;
  const context = canvas.getContext('2d', { willReadFrequently: true });
  const [x, y, w, h] = rect;
  const means = [];
  for (const t of times) {
    const seeked = next('seeked');
    video.currentTime = t;
    await seeked;
    // 'seeked' can come before the compositor holds the new frame: give it two frames' time.
    for (let i = 0; i < 2; ++i) await new Promise((resolve) => requestAnimationFrame(resolve));
    context.drawImage(video, 0, 0);
    const data = context.getImageData(x, y, w, h).data;
    const sum = [0, 0, 0];
    for (let i = 0; i < data.length; i += 4) for (let c = 0; c < 3; ++c) sum[c] += data[i + c];
    means.push(sum.map((s) => s / (w * h)));
  }
  let ended = false;
  try {
    const done = next('ended');
    video.currentTime = 0;
    await video.play();
    await done;
    ended = true;
  } catch (e) {
    ended = false;
  }
  return { ...describe(), ended, means };
}

main().catch((e) => {
  process.stderr.write(`video_plays: ${e.message}\n`);
  process.exit(1);
});
