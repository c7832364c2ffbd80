//! A real browser renders the report: headless Chromium loads the whole study's `index.html` at
//! a 1280 px desktop width and a small script measures the page as laid out (no horizontal
//! scroll, no SVG text cut off by its view box, no legend over a data point, no number wrapped
//! in its cell, no internal label such as "spec" or a YAML key in the text, one definitions
//! table) and writes the
//! results into the DOM, which `--dump-dom` reads back. A
//! screenshot must show a drawn page (ink and the palette's plot colours).
//! Under CI (`.ci/run` installs Chromium) a missing browser is a failure; elsewhere the test
//! says so and passes.

use std::path::{Path, PathBuf};
use std::process::Command;

const WIDTH: u32 = 1280;

/// Runs after the page's own script; records its measurements in `<pre id="measure">`.
const MEASURE: &str = r#"<script>
(function () {
  var r = { scrollWidth: document.documentElement.scrollWidth, innerWidth: window.innerWidth,
            figures: 0, texts: 0, legends: 0, points: 0, numbers: 0,
            clipped: [], covered: [], wrapped: [], jargon: [],
            definitionTables: document.querySelectorAll('table.definitions').length,
            definitionHeads: 0 };
  document.querySelectorAll('th').forEach(function (th) {
    if (th.textContent.trim() === 'Definition') r.definitionHeads++;
  });
  function inside(p, b) { return p.x > b.left && p.x < b.right && p.y > b.top && p.y < b.bottom; }
  document.querySelectorAll('svg.fig').forEach(function (svg, i) {
    r.figures++;
    var fig = svg.closest('figure'), id = fig ? fig.id : 'svg ' + i;
    var box = svg.getBoundingClientRect();
    svg.querySelectorAll('text').forEach(function (t) {
      if (!t.textContent.trim()) return;
      r.texts++;
      var b = t.getBoundingClientRect();
      if (b.left < box.left - 0.5 || b.right > box.right + 0.5 ||
          b.top < box.top - 0.5 || b.bottom > box.bottom + 0.5)
        r.clipped.push(id + ': "' + t.textContent + '"');
    });
    var legend = svg.querySelector('g.legend');
    if (!legend) return;
    r.legends++;
    var L = legend.getBoundingClientRect();
    svg.querySelectorAll('svg.data polyline, svg.data circle, g.notes circle').forEach(function (el) {
      var m = el.getScreenCTM(), pts = [];
      if (el.points) for (var k = 0; k < el.points.numberOfItems; k++) pts.push(el.points.getItem(k));
      else pts.push(new DOMPoint(el.cx.baseVal.value, el.cy.baseVal.value));
      pts.forEach(function (p) {
        r.points++;
        var q = new DOMPoint(p.x, p.y).matrixTransform(m);
        if (inside(q, L)) r.covered.push(id + ' at (' + q.x.toFixed(0) + ', ' + q.y.toFixed(0) + ')');
      });
    });
  });
  document.querySelectorAll('td.num, table.v td:not(.t)').forEach(function (td) {
    r.numbers++;
    var range = document.createRange();
    range.selectNodeContents(td);
    if (range.getClientRects().length > 1) r.wrapped.push(td.textContent);
  });
  // internal labels must not reach the reader: the engineering spec, its [U] marks, YAML keys
  // every text node, folded-in details included, scripts and styles not
  var text = '', walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  while (walk.nextNode()) {
    var tag = walk.currentNode.parentNode.nodeName.toLowerCase();
    if (tag !== 'script' && tag !== 'style') text += walk.currentNode.nodeValue + ' ';
  }
  r.jargon = (text.match(/.{0,40}(\bspec\b|\[U\]|\b[a-z]+_[a-z_]+\.[a-z_]+\b|\b(model|simulation|operating|analysis|crack|sweeps)\.(?!(md|yaml)\b)[a-z_]+\b).{0,20}/g) || []);
  var pre = document.createElement('pre');
  pre.id = 'measure';
  // the time to here (the page parsed and laid out) and, once it fires, to the load event:
  // recorded as information only, never asserted
  r.parsedMs = Math.round(performance.now());
  pre.textContent = JSON.stringify(r);
  document.body.appendChild(pre);
  window.addEventListener('load', function () {
    r.loadMs = Math.round(performance.now());
    pre.textContent = JSON.stringify(r);
  });
})();
</script>"#;

/// The page's own cost, without the measuring above: the time to the end of parsing, to the
/// first layout of the whole page (forced here) and to the load event.
const TIMING: &str = r#"<script>
(function () {
  var r = { parsedMs: Math.round(performance.now()) };
  document.body.offsetHeight;
  r.layoutMs = Math.round(performance.now());
  var pre = document.createElement('pre');
  pre.id = 'measure';
  pre.textContent = JSON.stringify(r);
  document.body.appendChild(pre);
  window.addEventListener('load', function () {
    r.loadMs = Math.round(performance.now());
    pre.textContent = JSON.stringify(r);
  });
})();
</script>"#;

/// How many times the page is loaded for its timing (the median is reported).
const TIMED_LOADS: usize = 5;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn chromium() -> Option<PathBuf> {
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .find_map(|name| {
            let out = Command::new("which").arg(name).output().ok()?;
            out.status
                .success()
                .then(|| PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()))
        })
}

fn headless(browser: &PathBuf, profile: &Path) -> Command {
    let mut c = Command::new(browser);
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
        "--hide-scrollbars",
    ])
    .arg(format!("--user-data-dir={}", profile.display()));
    c
}

/// The text of the first `<pre id="measure">` in the dumped DOM, unescaped.
fn measurements(dom: &str) -> serde_json::Value {
    let start = dom
        .find("<pre id=\"measure\">")
        .expect("the measuring script ran")
        + "<pre id=\"measure\">".len();
    let end = start + dom[start..].find("</pre>").unwrap();
    let text = dom[start..end]
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&");
    serde_json::from_str(&text).unwrap()
}

fn list(v: &serde_json::Value, key: &str) -> Vec<String> {
    v[key]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_str().unwrap().to_string())
        .collect()
}

#[test]
fn chromium_lays_out_the_whole_report_at_desktop_width() {
    let Some(browser) = chromium() else {
        assert!(
            !gearcrack::ci::is_ci(),
            "Chromium is required under CI: .ci/run installs it"
        );
        eprintln!("skipped: no Chromium on this machine (apt-get install chromium)");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let o = Command::new(env!("CARGO_BIN_EXE_gearcrack"))
        .arg("report")
        .arg("--experiments")
        .arg(root.join("experiments"))
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let index = out.join("index.html");
    let html = std::fs::read_to_string(&index).unwrap();
    assert!(
        html.len() <= 1_200_000,
        "index.html is {} bytes, more than 1.2 MB",
        html.len()
    );

    // the page as the browser lays it out, measured by a script added after the page's own
    let measured = dir.path().join("measured.html");
    std::fs::write(
        &measured,
        html.replace("</body>", &format!("{MEASURE}</body>")),
    )
    .unwrap();
    let o = headless(&browser, &dir.path().join("p1"))
        .arg(format!("--window-size={WIDTH},900"))
        .arg("--dump-dom")
        .arg(format!("file://{}", measured.display()))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let dom = String::from_utf8_lossy(&o.stdout);
    let m = measurements(&dom);
    let n = |k: &str| m[k].as_f64().unwrap();
    // information for the reader of the test log (not assertions: speed is not tested): the
    // page alone, loaded several times, with the machine's load average
    let timed = dir.path().join("timed.html");
    std::fs::write(&timed, html.replace("</body>", &format!("{TIMING}</body>"))).unwrap();
    let loads: Vec<serde_json::Value> = (0..TIMED_LOADS)
        .map(|k| {
            let o = headless(&browser, &dir.path().join(format!("t{k}")))
                .arg(format!("--window-size={WIDTH},900"))
                .arg("--dump-dom")
                .arg(format!("file://{}", timed.display()))
                .output()
                .unwrap();
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            measurements(&String::from_utf8_lossy(&o.stdout))
        })
        .collect();
    let med = |k: &str| median(loads.iter().map(|t| t[k].as_f64().unwrap()).collect());
    eprintln!(
        "index.html: {} bytes; headless Chromium at {WIDTH} px, median of {TIMED_LOADS} loads: parsed in {} ms, laid out at {} ms, load event at {} ms (load average {}); with the checks above: load event at {} ms",
        html.len(),
        med("parsedMs"),
        med("layoutMs"),
        med("loadMs"),
        std::fs::read_to_string("/proc/loadavg")
            .map(|l| l.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
            .unwrap_or_else(|_| "unknown".into()),
        m["loadMs"]
    );
    assert_eq!(n("innerWidth"), WIDTH as f64, "window width: {m}");
    assert!(
        n("scrollWidth") <= n("innerWidth"),
        "horizontal scroll at {WIDTH} px: the page is {} px wide",
        n("scrollWidth")
    );
    assert!(n("figures") >= 40.0, "inline figures measured: {m}");
    assert!(n("texts") > 1000.0 && n("numbers") > 500.0, "{m}");
    assert!(n("legends") > 10.0 && n("points") > 10_000.0, "{m}");
    // one definitions table for every indicator (paper Table 5 and the condition indicators)
    assert_eq!(n("definitionTables"), 1.0, "definitions tables: {m}");
    assert_eq!(
        n("definitionHeads"),
        1.0,
        "tables with a Definition column: {m}"
    );
    for (key, what) in [
        ("clipped", "SVG texts cut off by their view box"),
        ("covered", "data points under a legend"),
        ("wrapped", "numbers wrapped in their cells"),
        ("jargon", "internal labels in the page text"),
    ] {
        let found = list(&m, key);
        assert!(
            found.is_empty(),
            "{} {what}: {:?}",
            found.len(),
            &found[..found.len().min(12)]
        );
    }

    // a screenshot of the top of the page: not blank, and the first figures drawn in colour
    let png = dir.path().join("page.png");
    let o = headless(&browser, &dir.path().join("p2"))
        .arg(format!("--window-size={WIDTH},2400"))
        .arg(format!("--screenshot={}", png.display()))
        .arg(format!("file://{}", index.display()))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&png).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    let pixels: Vec<&[u8]> = buf[..info.buffer_size()].chunks(channels).collect();
    let total = pixels.len() as f64;
    let ink = pixels
        .iter()
        .filter(|p| p[..3].iter().any(|&v| v < 200))
        .count() as f64;
    // plot lines: the palette's blue (31, 119, 180) and orange (255, 127, 14), within a margin
    let near = |p: &[u8], c: [u8; 3]| p[..3].iter().zip(c).all(|(&a, b)| a.abs_diff(b) < 40);
    let plotted = pixels
        .iter()
        .filter(|p| near(p, [31, 119, 180]) || near(p, [255, 127, 14]))
        .count() as f64;
    assert!(
        ink / total > 0.02,
        "the page is blank ({:.3} % ink)",
        100.0 * ink / total
    );
    assert!(
        plotted / total > 0.002,
        "no plotted lines rendered ({:.4} % plot colour)",
        100.0 * plotted / total
    );
}
