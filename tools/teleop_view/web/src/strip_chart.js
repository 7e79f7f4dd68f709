// A strip chart of the stations' tracking errors [mm] over the last WINDOW_S seconds, on a 2D
// canvas. Time going back (a replay seek) starts it afresh.
const WINDOW_S = 10;
const COLORS = { master: '#7fc4ff', mapper: '#b48cff', slave: '#ff8c42' };

export class StripChart {
  constructor(canvas) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.series = {};
    this.lastT = -Infinity;
  }

  /** values: {station: tracking error [m]} at time t [s]. */
  add(t, values) {
    if (t < this.lastT) this.series = {};
    this.lastT = t;
    for (const [name, v] of Object.entries(values)) {
      if (typeof v !== 'number' || !Number.isFinite(v)) continue;
      const s = (this.series[name] = this.series[name] || []);
      s.push([t, v * 1e3]);
      while (s.length && s[0][0] < t - WINDOW_S) s.shift();
    }
    this.draw(t);
  }

  draw(t) {
    const { canvas, context: g } = this;
    const w = canvas.width, h = canvas.height;
    g.fillStyle = '#15171c';
    g.fillRect(0, 0, w, h);
    let max = 1;
    for (const s of Object.values(this.series)) for (const [, v] of s) max = Math.max(max, v);
    g.fillStyle = '#889';
    g.font = '10px sans-serif';
    g.fillText(`tracking error [mm], max ${max.toFixed(2)}; last ${WINDOW_S} s`, 4, 11);
    let legendX = w - 4;
    for (const [name, s] of Object.entries(this.series).sort()) {
      g.strokeStyle = COLORS[name] || '#ddd';
      g.beginPath();
      s.forEach(([ts, v], i) => {
        const x = w - ((t - ts) / WINDOW_S) * w;
        const y = h - 4 - (v / max) * (h - 20);
        if (i === 0) g.moveTo(x, y); else g.lineTo(x, y);
      });
      g.stroke();
      g.fillStyle = g.strokeStyle;
      legendX -= g.measureText(name).width + 8;
      g.fillText(name, legendX, 11);
    }
  }
}
