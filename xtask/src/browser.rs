//! `cargo xtask browser`: `viewer.html` tested in a real browser (headless Chromium).
//!
//! Installs Debian's `chromium` and `chromium-driver` with apt-get when they are missing (as
//! root, or through sudo) and fails loudly when it cannot. Then, through chromedriver
//! (WebDriver, driven by the fantoccini crate):
//!
//! 1. plans the paper scenario with the `sead` binary into `target/browser/paper/` and a
//!    generated 50-UAV / 2 000-threat scenario into `target/browser/big/`;
//! 2. opens each `viewer.html` and checks that it loaded nothing from outside, that it drew
//!    one path per UAV with every primitive and every threat, that the threat layer is
//!    painted at every threat's centre and the path layer at the middle of every primitive
//!    (both mapped to the screen with the viewer's own transform);
//! 3. moves the slider to several times, multiples of the simulation step, and checks that
//!    every UAV marker sits where `sead_sim::trajectory::sample_flight` (the Rust code that
//!    writes `trajectory.csv`) puts the UAV then: the page's position within 1e-6 m, the
//!    marker within 1 pixel, and the marker layer painted there;
//! 4. hovers a UAV marker and a threat with the real mouse and clicks a marker (the tooltip,
//!    the details panel and the table's selected row follow), presses play and checks the
//!    time runs and the frames stay cheap (big scenario, means: a marker frame under 8 ms, a
//!    hover hit test under 4 ms; the static layers under 1.5 s);
//! 5. saves screenshots in `target/browser/*.png`.

mod big_scenario;

use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context, ensure};
use fantoccini::actions::{InputSource, MouseActions, PointerAction};
use fantoccini::{Client, ClientBuilder, Locator};
use sead_geom::Primitive;
use sead_sim::report::Report;
use sead_sim::trajectory::sample_flight;
use serde_json::{Value, json};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {}

/// Browser window size, CSS pixels (device scale factor 1).
const WINDOW_PX: (u32, u32) = (1280, 1000);
/// How far a marker may be from where the trajectory puts it, pixels.
const MARKER_TOLERANCE_PX: f64 = 1.0;

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Runs the browser test.
pub fn run(_args: Args) -> anyhow::Result<()> {
    let started = Instant::now();
    ensure_browser()?;
    let out = workspace_root().join("target/browser");
    std::fs::create_dir_all(&out)?;
    let sead = crate::golden::sead_binary()?;
    let paper = plan(&sead, &out.join("paper"), None)?;
    let big_file = out.join("browser-50x2000.json");
    std::fs::write(&big_file, big_scenario::scenario_json(7))?;
    let big = plan(&sead, &out.join("big"), Some(&big_file))?;
    ensure!(
        big.report.uavs.len() == big_scenario::UAVS,
        "the big scenario lost UAVs"
    );
    println!(
        "planned both scenarios in {:.1} s",
        started.elapsed().as_secs_f64()
    );

    let driver = Driver::start()?;
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let result = runtime.block_on(async {
        let client = driver.session().await?;
        let checked = async {
            check_viewer(&client, &paper, &out, "paper").await?;
            check_viewer(&client, &big, &out, "big").await
        }
        .await;
        let _ = client.close().await;
        checked
    });
    drop(driver);
    result?;
    println!(
        "browser: every check passed in {:.1} s; screenshots in {}",
        started.elapsed().as_secs_f64(),
        out.display()
    );
    Ok(())
}

/// A planned mission: its output directory and its report.
struct Planned {
    dir: PathBuf,
    report: Report,
}

/// `sead plan [file] --out dir`; the default (paper) scenario when `file` is `None`.
fn plan(sead: &Path, dir: &Path, file: Option<&Path>) -> anyhow::Result<Planned> {
    let _ = std::fs::remove_dir_all(dir);
    let mut cmd = Command::new(sead);
    cmd.arg("plan").arg("--quiet");
    if let Some(f) = file {
        cmd.arg(f);
    }
    let status = cmd
        .arg("--out")
        .arg(dir)
        .status()
        .with_context(|| format!("could not start {}", sead.display()))?;
    ensure!(status.success(), "`sead plan` failed ({status})");
    let text = std::fs::read_to_string(dir.join("report.json"))?;
    let report = Report::from_json(&text)?;
    ensure!(
        dir.join("viewer.html").is_file(),
        "sead plan wrote no viewer.html"
    );
    Ok(Planned {
        dir: dir.to_path_buf(),
        report,
    })
}

// ---- the browser and its driver ----

fn on_path(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program}")])
        .stdout(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Installs `chromium` and `chromium-driver` from Debian when either is missing.
fn ensure_browser() -> anyhow::Result<()> {
    if on_path("chromium") && on_path("chromedriver") {
        return Ok(());
    }
    println!("==> installing chromium and chromium-driver with apt-get");
    let is_root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    let apt = |args: &[&str]| -> anyhow::Result<()> {
        let mut cmd = if is_root {
            Command::new("apt-get")
        } else {
            let mut c = Command::new("sudo");
            c.args(["-n", "apt-get"]);
            c
        };
        let status = cmd
            .args(args)
            .env("DEBIAN_FRONTEND", "noninteractive")
            .status()
            .context("could not start apt-get (or sudo)")?;
        ensure!(
            status.success(),
            "`apt-get {}` failed ({status})",
            args.join(" ")
        );
        Ok(())
    };
    apt(&["update", "-q"])?;
    apt(&["install", "-y", "-q", "chromium", "chromium-driver"])?;
    ensure!(
        on_path("chromium") && on_path("chromedriver"),
        "chromium and chromedriver are still missing after apt-get install"
    );
    Ok(())
}

/// A chromedriver process on a free local port, stopped when dropped.
struct Driver {
    child: Child,
    url: String,
}

impl Driver {
    fn start() -> anyhow::Result<Self> {
        let port = TcpListener::bind("127.0.0.1:0")?.local_addr()?.port();
        let child = Command::new("chromedriver")
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .context("could not start chromedriver")?;
        let driver = Self {
            child,
            url: format!("http://127.0.0.1:{port}"),
        };
        let deadline = Instant::now() + Duration::from_secs(20);
        while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
            ensure!(
                Instant::now() < deadline,
                "chromedriver did not listen on {port}"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        Ok(driver)
    }

    async fn session(&self) -> anyhow::Result<Client> {
        let mut caps = serde_json::Map::new();
        caps.insert(
            "goog:chromeOptions".to_owned(),
            json!({
                "binary": "/usr/bin/chromium",
                "args": ["--headless=new", "--no-sandbox", "--disable-gpu",
                    "--disable-dev-shm-usage", "--hide-scrollbars",
                    "--force-device-scale-factor=1",
                    format!("--window-size={},{}", WINDOW_PX.0, WINDOW_PX.1)],
            }),
        );
        let client = ClientBuilder::new(hyper_util::client::legacy::connect::HttpConnector::new())
            .capabilities(caps)
            .connect(&self.url)
            .await
            .context("could not open a Chromium session through chromedriver")?;
        client.set_window_size(WINDOW_PX.0, WINDOW_PX.1).await?;
        Ok(client)
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

// ---- the checks ----

/// Runs `script` (a function body; `arguments` holds `args`) in the page.
async fn js(client: &Client, script: &str, args: Vec<Value>) -> anyhow::Result<Value> {
    client
        .execute(script, args)
        .await
        .with_context(|| format!("script failed: {script}"))
}

fn num(v: &Value, what: &str) -> anyhow::Result<f64> {
    v.as_f64()
        .with_context(|| format!("{what}: not a number: {v}"))
}

/// The viewer's world-to-screen transform (client pixels).
#[derive(Clone, Copy)]
struct Transform {
    px_per_m: f64,
    offset_x: f64,
    offset_y: f64,
}

impl Transform {
    async fn read(client: &Client) -> anyhow::Result<Self> {
        let t = js(client, "return window.seadViewer.transform();", vec![]).await?;
        Ok(Self {
            px_per_m: num(&t["px_per_m"], "px_per_m")?,
            offset_x: num(&t["offset_x"], "offset_x")?,
            offset_y: num(&t["offset_y"], "offset_y")?,
        })
    }

    fn screen(self, x_m: f64, y_m: f64) -> (f64, f64) {
        (
            self.offset_x + self.px_per_m * x_m,
            self.offset_y - self.px_per_m * y_m,
        )
    }
}

async fn check_viewer(
    client: &Client,
    planned: &Planned,
    out: &Path,
    name: &str,
) -> anyhow::Result<()> {
    let started = Instant::now();
    let page = planned.dir.join("viewer.html").canonicalize()?;
    client.goto(&format!("file://{}", page.display())).await?;
    let ready = js(
        client,
        "return typeof window.seadViewer === 'object';",
        vec![],
    )
    .await?;
    ensure!(
        ready == json!(true),
        "{name}: the viewer did not start (script error?)"
    );
    let report = &planned.report;
    let resources = js(
        client,
        "return performance.getEntriesByType('resource').length;",
        vec![],
    )
    .await?;
    ensure!(
        resources == json!(0),
        "{name}: the page loaded {resources} resources"
    );

    check_counts(client, report, name).await?;
    let transform = Transform::read(client).await?;
    check_layers(client, report, transform, name).await?;
    check_markers(client, report, transform, name).await?;
    check_interaction(client, report, transform, name).await?;
    check_playing(client, name, name == "big").await?;
    // The screenshot shows the mission at two thirds of the way, U1 selected.
    let end = report.uavs.iter().map(|u| u.arrival_s).fold(0.0, f64::max);
    js(
        client,
        "window.seadViewer.setTime(arguments[0]);",
        vec![json!(end * 0.66)],
    )
    .await?;
    let png = client.screenshot().await?;
    let shot = out.join(format!("{name}.png"));
    std::fs::write(&shot, png)?;
    println!(
        "{name}: {} UAVs, {} threats: every check passed in {:.1} s; {}",
        report.uavs.len(),
        report.scenario.scenario.threats.len(),
        started.elapsed().as_secs_f64(),
        shot.display()
    );
    Ok(())
}

async fn check_counts(client: &Client, report: &Report, name: &str) -> anyhow::Result<()> {
    let counts = js(
        client,
        "const v = window.seadViewer; return [v.pathCount(), v.pieceCount(), v.threatCount(), v.uavIds()];",
        vec![],
    )
    .await?;
    let paths = report.uavs.iter().filter(|u| !u.path.is_empty()).count();
    let pieces: usize = report.uavs.iter().map(|u| u.path.len()).sum();
    let threats = report.scenario.scenario.threats.len();
    ensure!(
        counts[0] == json!(paths),
        "{name}: {} paths drawn, {paths} expected",
        counts[0]
    );
    ensure!(
        counts[1] == json!(pieces),
        "{name}: {} primitives drawn, {pieces} expected",
        counts[1]
    );
    ensure!(
        counts[2] == json!(threats),
        "{name}: {} threats drawn, {threats} expected",
        counts[2]
    );
    let ids: Vec<&str> = report.uavs.iter().map(|u| u.uav_id.as_str()).collect();
    ensure!(counts[3] == json!(ids), "{name}: UAV ids {}", counts[3]);
    let rows = client.find_all(Locator::Css("#uav-table tbody tr")).await?;
    ensure!(rows.len() == ids.len(), "{name}: {} table rows", rows.len());
    println!("{name}: {paths} paths ({pieces} primitives) and {threats} threats drawn");
    Ok(())
}

/// Reads the canvas `layer`'s pixels at client `points`: for each, the 3 x 3 pixels around
/// it as `[r, g, b, a]`.
async fn pixels(
    client: &Client,
    layer: &str,
    points: &[(f64, f64)],
) -> anyhow::Result<Vec<Vec<[u8; 4]>>> {
    let pts: Vec<Value> = points.iter().map(|&(x, y)| json!([x, y])).collect();
    let script = "const c = document.getElementById(arguments[0]);
        const r = c.getBoundingClientRect(); const k = c.width / r.width;
        const ctx = c.getContext('2d');
        return arguments[1].map(function (p) {
          const x = Math.floor((p[0] - r.left) * k) - 1, y = Math.floor((p[1] - r.top) * k) - 1;
          const d = ctx.getImageData(x, y, 3, 3).data; const out = [];
          for (let i = 0; i < d.length; i += 4) out.push([d[i], d[i + 1], d[i + 2], d[i + 3]]);
          return out; });";
    let v = js(client, script, vec![json!(layer), Value::Array(pts)]).await?;
    Ok(serde_json::from_value(v)?)
}

/// A point inside each threat: its centre (the centroid for triangles and polygons).
fn threat_centres(report: &Report) -> Vec<(f64, f64)> {
    use sead_geom::ThreatSpec;
    report
        .scenario
        .scenario
        .threats
        .iter()
        .map(|t| match t {
            ThreatSpec::Circle { center_m, .. }
            | ThreatSpec::Triangle { center_m, .. }
            | ThreatSpec::Ellipse { center_m, .. } => (center_m[0], center_m[1]),
            ThreatSpec::Polygon { vertices_m } => {
                let n = vertices_m.len().max(1) as f64;
                let (sx, sy) = vertices_m
                    .iter()
                    .fold((0.0, 0.0), |(a, b), v| (a + v[0], b + v[1]));
                (sx / n, sy / n)
            }
        })
        .collect()
}

/// The threat layer is painted (red) at every threat's centre and the path layer at the
/// middle of every primitive.
async fn check_layers(
    client: &Client,
    report: &Report,
    transform: Transform,
    name: &str,
) -> anyhow::Result<()> {
    let centres: Vec<(f64, f64)> = threat_centres(report)
        .into_iter()
        .map(|(x, y)| transform.screen(x, y))
        .collect();
    let colours = pixels(client, "layer-threats", &centres).await?;
    for (i, around) in colours.iter().enumerate() {
        // Threat red, alone or over the area's near-white: red well above green and blue.
        let red = |c: &[u8; 4]| {
            c[3] > 0 && c[0] > c[1].saturating_add(20) && c[0] > c[2].saturating_add(20)
        };
        ensure!(
            around.iter().any(red),
            "{name}: threat {} is not painted at its centre ({around:?})",
            i + 1
        );
    }
    let mut middles = Vec::new();
    let mut owners = Vec::new();
    for u in &report.uavs {
        for piece in &u.path {
            let p: Primitive = piece.primitive();
            let m = p.point_at(p.length_m() / 2.0);
            middles.push(transform.screen(m.x, m.y));
            owners.push(u.uav_id.as_str());
        }
    }
    let colours = pixels(client, "layer-paths", &middles).await?;
    for (around, owner) in colours.iter().zip(&owners) {
        ensure!(
            around.iter().any(|c| c[3] > 0),
            "{name}: a primitive of {owner} is not drawn"
        );
    }
    Ok(())
}

/// At several times, every marker is where the Rust trajectory puts its UAV.
async fn check_markers(
    client: &Client,
    report: &Report,
    transform: Transform,
    name: &str,
) -> anyhow::Result<()> {
    let step = report.settings.simulation_step_s;
    let end = report.uavs.iter().map(|u| u.arrival_s).fold(0.0, f64::max);
    let last_k = (end / step).ceil() as usize;
    let mut ks: Vec<usize> = [0.0, 0.13, 0.37, 0.5, 0.71, 0.93, 1.0]
        .iter()
        .map(|f| (f * last_k as f64).round() as usize)
        .collect();
    // A time inside a circling loop, where there is one.
    for u in &report.uavs {
        if let sead_sim::report::ManeuverReport::Circling {
            at_m, speed_mps, ..
        } = u.maneuver
        {
            ks.push(((at_m / speed_mps + 20.0) / step).round() as usize);
            break;
        }
    }
    let flights: Vec<_> = report
        .uavs
        .iter()
        .map(|u| {
            let prims: Vec<Primitive> = u.path.iter().map(|p| p.primitive()).collect();
            let speed = u.speed_profile.first().map_or(0.0, |s| s.speed_mps);
            sample_flight(&prims, speed, u.arrival_s, step)
        })
        .collect();
    let ids: Vec<&str> = report.uavs.iter().map(|u| u.uav_id.as_str()).collect();
    let mut previous: Option<Vec<(f64, f64)>> = None;
    let mut moved = 0;
    for &k in &ks {
        let t = k as f64 * step;
        // The slider itself, as a user moves it.
        let got = js(
            client,
            "const s = document.getElementById('time'); s.value = String(arguments[0]);
             s.dispatchEvent(new Event('input', {bubbles: true}));
             const v = window.seadViewer, t = arguments[0];
             return arguments[1].map(function (id) {
               return [v.markerScreenPosition(id), v.positionAt(id, t)]; });",
            vec![json!(t), json!(ids)],
        )
        .await?;
        let time_now = num(
            &js(client, "return window.seadViewer.time();", vec![]).await?,
            "time",
        )?;
        ensure!(
            (time_now - t.min(end)).abs() < 1e-9,
            "{name}: slider at {time_now}, not {t}"
        );
        let mut expected = Vec::new();
        for (i, u) in report.uavs.iter().enumerate() {
            // After its arrival a UAV stays at the rendezvous point: its last sample.
            let samples = &flights[i];
            let sample = samples.get(k).or(samples.last()).context("no samples")?;
            let (ex, ey) = transform.screen(sample.position.x, sample.position.y);
            let marker = &got[i][0];
            let (mx, my) = (
                num(&marker["x"], "marker x")?,
                num(&marker["y"], "marker y")?,
            );
            let world = &got[i][1];
            let (wx, wy) = (num(&world["x_m"], "x_m")?, num(&world["y_m"], "y_m")?);
            ensure!(
                (wx - sample.position.x).hypot(wy - sample.position.y) < 1e-6,
                "{name}: at t = {t} s the page puts {} at ({wx}, {wy}), the trajectory at {:?}",
                u.uav_id,
                sample.position
            );
            let off = (mx - ex).hypot(my - ey);
            ensure!(
                off <= MARKER_TOLERANCE_PX,
                "{name}: at t = {t} s the marker of {} is {off:.2} px from its position",
                u.uav_id
            );
            expected.push((ex, ey));
        }
        let painted = pixels(client, "layer-markers", &expected).await?;
        for (around, id) in painted.iter().zip(&ids) {
            ensure!(
                around.iter().any(|c| c[3] > 0),
                "{name}: no marker drawn for {id} at t = {t} s"
            );
        }
        if let Some(prev) = &previous {
            moved += prev
                .iter()
                .zip(&expected)
                .filter(|(a, b)| (a.0 - b.0).hypot(a.1 - b.1) > 3.0)
                .count();
        }
        previous = Some(expected);
    }
    ensure!(moved > 0, "{name}: no marker moved");
    println!(
        "{name}: markers of {} UAVs at {} slider times within {MARKER_TOLERANCE_PX} px of the trajectory",
        ids.len(),
        ks.len()
    );
    Ok(())
}

/// Moves the real mouse to a client point.
async fn mouse_to(client: &Client, x: f64, y: f64) -> anyhow::Result<()> {
    let moves = MouseActions::new("mouse".to_owned()).then(PointerAction::MoveTo {
        duration: Some(Duration::from_millis(20)),
        x: x.round(),
        y: y.round(),
    });
    client.perform_actions(moves).await?;
    Ok(())
}

async fn text_of(client: &Client, css: &str) -> anyhow::Result<String> {
    Ok(client.find(Locator::Css(css)).await?.text().await?)
}

/// Hover a marker (tooltip), click it (details, table row), hover a threat (tooltip).
async fn check_interaction(
    client: &Client,
    report: &Report,
    transform: Transform,
    name: &str,
) -> anyhow::Result<()> {
    let end = report.uavs.iter().map(|u| u.arrival_s).fold(0.0, f64::max);
    js(
        client,
        "window.seadViewer.setTime(arguments[0]);",
        vec![json!(end * 0.3)],
    )
    .await?;
    let id = report.uavs[0].uav_id.as_str();
    let m = js(
        client,
        "return window.seadViewer.markerScreenPosition(arguments[0]);",
        vec![json!(id)],
    )
    .await?;
    let (mx, my) = (num(&m["x"], "x")?, num(&m["y"], "y")?);
    mouse_to(client, mx, my).await?;
    let tip = text_of(client, "#tooltip").await?;
    ensure!(
        tip.contains(&format!("UAV: {id}")),
        "{name}: hovering {id} shows {tip:?}"
    );
    let click = MouseActions::new("mouse".to_owned())
        .then(PointerAction::Down { button: 0 })
        .then(PointerAction::Up { button: 0 });
    client.perform_actions(click).await?;
    let details = text_of(client, "#details").await?;
    ensure!(
        details.contains(id) && details.contains("maneuver"),
        "{name}: details {details:?}"
    );
    let selected = text_of(client, "#uav-table tbody tr.selected td").await?;
    ensure!(selected.contains(id), "{name}: selected row {selected:?}");
    // A threat centre away from every marker.
    let hit = js(
        client,
        "return arguments[0].map(function (p) { return window.seadViewer.hitTest(p[0], p[1]); });",
        vec![Value::Array(
            threat_centres(report)
                .iter()
                .map(|&(x, y)| {
                    let (a, b) = transform.screen(x, y);
                    json!([a, b])
                })
                .collect(),
        )],
    )
    .await?;
    let free = hit
        .as_array()
        .context("hit tests")?
        .iter()
        .position(|h| h["kind"] == json!("threat"))
        .context("every threat centre is under a marker")?;
    let (tx, ty) = threat_centres(report)[free];
    let (sx, sy) = transform.screen(tx, ty);
    mouse_to(client, sx, sy).await?;
    let tip = text_of(client, "#tooltip").await?;
    ensure!(
        tip.contains("threat: #"),
        "{name}: hovering a threat shows {tip:?}"
    );
    mouse_to(client, 2.0, 2.0).await?;
    Ok(())
}

/// Play for a while: time runs, and (for the big scenario) frames stay cheap.
async fn check_playing(client: &Client, name: &str, timed: bool) -> anyhow::Result<()> {
    js(client, "window.seadViewer.setTime(0);", vec![]).await?;
    let play = client.find(Locator::Id("play")).await?;
    play.click().await?;
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let played = js(
        client,
        "return [window.seadViewer.time(), window.seadViewer.stats()];",
        vec![],
    )
    .await?;
    play.click().await?;
    let t = num(&played[0], "time")?;
    ensure!(t > 0.0, "{name}: play did not move the time");
    let stats = &played[1];
    let list = |key: &str| -> Vec<f64> {
        stats[key]
            .as_array()
            .map(|a| a.iter().filter_map(Value::as_f64).collect())
            .unwrap_or_default()
    };
    let frames = list("frames_ms");
    let intervals = list("raf_intervals_ms");
    let statics: Vec<f64> = stats["static_renders"]
        .as_array()
        .map(|a| a.iter().filter_map(|s| s["ms"].as_f64()).collect())
        .unwrap_or_default();
    let hits = list("hit_tests_ms");
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    println!(
        "{name}: played {} frames in 1.5 s (mean interval {:.1} ms); marker frame mean {:.2} ms, max {:.2} ms; static layers max {:.0} ms; hover hit test mean {:.2} ms, max {:.2} ms",
        intervals.len(),
        mean(&intervals),
        mean(&frames),
        max(&frames),
        max(&statics),
        mean(&hits),
        max(&hits)
    );
    ensure!(
        intervals.len() >= 10,
        "{name}: only {} frames in 1.5 s",
        intervals.len()
    );
    if timed {
        ensure!(
            mean(&frames) < 8.0,
            "{name}: marker frames take {:.2} ms",
            mean(&frames)
        );
        ensure!(
            max(&statics) < 1500.0,
            "{name}: static layers take {:.0} ms",
            max(&statics)
        );
        ensure!(
            mean(&hits) < 4.0,
            "{name}: hover hit tests take {:.2} ms",
            mean(&hits)
        );
    }
    Ok(())
}
