//! `cargo xtask slurm`: the study of docs/scaling.md run four ways, plainly, under GNU
//! parallel, as a Kubernetes indexed Job's pods would run it, and as a real Slurm job array
//! on a one-node cluster started here; the merged tables must be the same bytes and the
//! records the same (but for their wall times).
//!
//! Every command comes from the `sead-…` blocks of docs/scaling.md, so the page is what is
//! tested. Debian's `slurm-wlm`, `munge` and `parallel` are installed with apt-get when
//! missing (as root, or through `sudo -n`). The cluster (munged with a fresh key, slurmctld,
//! slurmd; `proctrack/linuxproc`, `task/none`, `select/cons_tres`) lives in a temporary
//! directory and its daemons are stopped on success and on failure. Nothing is skipped: a
//! missing tool or a cluster that does not come up fails the task.

use std::collections::BTreeMap;
use std::fs;
use std::io::Read as _;
use std::net::TcpListener;
use std::os::unix::fs::PermissionsExt as _;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context, bail, ensure};

/// Arguments.
#[derive(clap::Args, Default)]
pub struct Args {
    /// Keep the study directories (target/slurm-study) and the cluster's logs.
    #[arg(long)]
    keep: bool,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The tools the task needs and the Debian package of each.
const TOOLS: [(&str, &str); 6] = [
    ("sbatch", "slurm-wlm"),
    ("slurmctld", "slurm-wlm"),
    ("slurmd", "slurm-wlm"),
    ("munged", "munge"),
    ("munge", "munge"),
    ("parallel", "parallel"),
];

fn on_path(tool: &str) -> bool {
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path)
        .chain(["/usr/sbin".into(), "/sbin".into()])
        .any(|dir| dir.join(tool).is_file())
}

fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
}

/// `apt-get args`, as root or through `sudo -n`.
fn apt_get(args: &[&str]) -> anyhow::Result<bool> {
    let mut command = if is_root() {
        Command::new("apt-get")
    } else {
        let mut c = Command::new("sudo");
        c.args(["-n", "apt-get"]);
        c
    };
    command.env("DEBIAN_FRONTEND", "noninteractive").args(args);
    Ok(command
        .status()
        .context("cannot run apt-get (nor sudo apt-get)")?
        .success())
}

/// Installs the Debian packages of the missing tools.
fn ensure_tools() -> anyhow::Result<()> {
    let mut packages: Vec<&str> = TOOLS
        .iter()
        .filter(|(tool, _)| !on_path(tool))
        .map(|(_, package)| *package)
        .collect();
    packages.dedup();
    if packages.is_empty() {
        return Ok(());
    }
    println!("slurm: installing {} with apt-get", packages.join(", "));
    let mut install = vec!["install", "-y", "--no-install-recommends"];
    install.extend(&packages);
    if !apt_get(&install)? {
        ensure!(
            apt_get(&["update"])? && apt_get(&install)?,
            "could not install {} with apt-get (as root or with sudo -n)",
            packages.join(", ")
        );
    }
    let missing: Vec<&str> = TOOLS
        .iter()
        .filter(|(tool, _)| !on_path(tool))
        .map(|(tool, _)| *tool)
        .collect();
    ensure!(
        missing.is_empty(),
        "still missing after apt-get: {}",
        missing.join(", ")
    );
    Ok(())
}

/// The `sead-…` fenced blocks of docs/scaling.md by name (the word after the language).
fn doc_blocks() -> anyhow::Result<BTreeMap<String, String>> {
    let path = workspace_root().join("docs/scaling.md");
    let text = fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let mut blocks = BTreeMap::new();
    let mut current: Option<(String, String)> = None;
    for line in text.lines() {
        if let Some((name, body)) = &mut current {
            if line.starts_with("```") {
                blocks.insert(std::mem::take(name), std::mem::take(body));
                current = None;
            } else {
                body.push_str(line);
                body.push('\n');
            }
        } else if let Some(info) = line.strip_prefix("```")
            && let Some(name) = info.split_whitespace().nth(1)
            && name.starts_with("sead-")
        {
            current = Some((name.to_owned(), String::new()));
        }
    }
    for name in [
        "sead-generate",
        "sead-plain",
        "sead-parallel",
        "sead-slurm",
        "sead-slurm-merge",
        "sead-k8s",
    ] {
        ensure!(
            blocks.contains_key(name),
            "docs/scaling.md has no ```… {name} block"
        );
    }
    Ok(blocks)
}

/// Environment of every command: `sead` first on PATH, the study directory in STUDY.
struct Env {
    path: String,
    study: PathBuf,
}

impl Env {
    fn command(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.env("PATH", &self.path)
            .env("STUDY", &self.study)
            .env("PARALLEL", "--will-cite")
            .env_remove("SLURM_ARRAY_TASK_ID")
            .env_remove("JOB_COMPLETION_INDEX");
        c
    }

    /// Runs `script` with bash (`-euo pipefail`), printing it first.
    fn bash(&self, what: &str, script: &str) -> anyhow::Result<()> {
        println!(
            "\n--> {what} (STUDY={})\n{}",
            self.study.display(),
            script.trim_end()
        );
        let status = self
            .command("bash")
            .args(["-euo", "pipefail", "-c", script])
            .status()
            .with_context(|| format!("cannot run bash for {what}"))?;
        ensure!(status.success(), "{what} failed ({status})");
        Ok(())
    }
}

/// Builds `sead` and returns a PATH with it first.
fn sead_path(work: &Path) -> anyhow::Result<String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let status = Command::new(&cargo)
        .args(["build", "-p", "sead-sim", "--bin", "sead"])
        .status()
        .context("cannot run cargo build")?;
    ensure!(
        status.success(),
        "cargo build -p sead-sim --bin sead failed"
    );
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(|| workspace_root().join("target"), PathBuf::from);
    let sead = target
        .join("debug/sead")
        .canonicalize()
        .context("the built sead binary")?;
    let bin = work.join("bin");
    fs::create_dir_all(&bin)?;
    let link = bin.join("sead");
    let _ = fs::remove_file(&link);
    std::os::unix::fs::symlink(&sead, &link)?;
    let old = std::env::var("PATH").unwrap_or_default();
    Ok(format!("{}:{old}:/usr/sbin:/sbin", bin.display()))
}

/// Runs the task.
pub fn run(args: Args) -> anyhow::Result<()> {
    let started = Instant::now();
    ensure_tools()?;
    let blocks = doc_blocks()?;
    let work = workspace_root().join("target/slurm-study");
    let _ = fs::remove_dir_all(&work);
    fs::create_dir_all(&work)?;
    let path = sead_path(&work)?;
    let env = |way: &str| Env {
        path: path.clone(),
        study: work.join(way),
    };
    let mut times = Vec::new();
    for way in ["plain", "parallel", "k8s", "slurm"] {
        let t = Instant::now();
        let env = env(way);
        fs::create_dir_all(&env.study)?;
        env.bash("generate", &blocks["sead-generate"])?;
        match way {
            "plain" => env.bash("one machine", &blocks["sead-plain"])?,
            "parallel" => env.bash("GNU parallel", &blocks["sead-parallel"])?,
            "k8s" => kubernetes(&env, &blocks["sead-k8s"])?,
            _ => slurm(&env, &blocks["sead-slurm"], &args)?,
        }
        if way == "slurm" {
            env.bash("merge", &blocks["sead-slurm-merge"])?;
        }
        times.push((way, t.elapsed().as_secs_f64()));
    }
    let plain = work.join("plain/out");
    for way in ["parallel", "k8s", "slurm"] {
        same_study(&plain, &work.join(way).join("out"), way)?;
    }
    let table = fs::read_to_string(plain.join("study.md"))?;
    println!("\n{table}");
    for (way, s) in &times {
        println!("slurm: {way}: {s:.1} s");
    }
    println!(
        "slurm: the four ways give the same study.md and study.json, byte for byte, and the same records ({:.1} s in all)",
        started.elapsed().as_secs_f64()
    );
    if !args.keep {
        let _ = fs::remove_dir_all(&work);
    }
    Ok(())
}

/// The tables are the same bytes, the records the same but for `wall_time_s`.
fn same_study(reference: &Path, other: &Path, way: &str) -> anyhow::Result<()> {
    for name in [
        "study.md",
        "study.json",
        "length-boxplot.svg",
        "spread-boxplot.svg",
    ] {
        let a = fs::read(reference.join(name)).with_context(|| format!("plain {name}"))?;
        let b = fs::read(other.join(name)).with_context(|| format!("{way} {name}"))?;
        ensure!(a == b, "{way}: {name} differs from the plain run's");
    }
    let records = |dir: &Path| -> anyhow::Result<Vec<serde_json::Value>> {
        fs::read_to_string(dir.join("runs.jsonl"))?
            .lines()
            .map(|line| {
                let mut v: serde_json::Value = serde_json::from_str(line)?;
                if let Some(o) = v.as_object_mut() {
                    o.remove("wall_time_s");
                }
                Ok(v)
            })
            .collect()
    };
    let (a, b) = (records(reference)?, records(other)?);
    ensure!(!a.is_empty(), "the plain study has no run");
    ensure!(a == b, "{way}: the records differ from the plain run's");
    Ok(())
}

/// The Job manifest's pod command, run once per completion index as Kubernetes would.
fn kubernetes(env: &Env, manifest: &str) -> anyhow::Result<()> {
    ensure!(
        manifest.contains("completionMode: Indexed"),
        "the Job manifest is not an indexed Job"
    );
    let completions: usize = manifest
        .lines()
        .find_map(|l| l.trim().strip_prefix("completions:"))
        .context("the Job manifest has no completions")?
        .trim()
        .parse()?;
    let line = manifest
        .lines()
        .map(str::trim)
        .find_map(|l| l.strip_prefix("- ").filter(|c| c.starts_with("sead batch")))
        .context("the Job manifest runs no `sead batch`")?;
    ensure!(
        line.contains(&format!("--shards {completions}")),
        "the pods' --shards differs from the Job's completions {completions}"
    );
    println!("\n--> Kubernetes indexed Job, {completions} pods: {line}");
    for index in 0..completions {
        let status = env
            .command("sh")
            .args(["-c", line])
            .env("JOB_COMPLETION_INDEX", index.to_string())
            .status()?;
        ensure!(status.success(), "pod {index} failed ({status})");
    }
    let status = env
        .command("sead")
        .arg("merge")
        .arg(env.study.join("out"))
        .args(["--expect", &completions.to_string()])
        .status()?;
    ensure!(status.success(), "merging the pods' shards failed");
    Ok(())
}

/// The array job of docs/scaling.md on a one-node cluster started for it.
fn slurm(env: &Env, script: &str, args: &Args) -> anyhow::Result<()> {
    let cluster = Cluster::start(args.keep)?;
    let script_path = env.study.join("study.sbatch");
    fs::write(&script_path, script)?;
    println!(
        "\n--> Slurm: sbatch --wait {}\n{}",
        script_path.display(),
        script.trim_end()
    );
    let t = Instant::now();
    let output = env
        .command("sbatch")
        .env("SLURM_CONF", &cluster.conf)
        .arg("--wait")
        .arg(format!("--chdir={}", env.study.display()))
        .arg(&script_path)
        .output()
        .context("cannot run sbatch")?;
    print!("{}", String::from_utf8_lossy(&output.stdout));
    let logs = task_logs(&env.study);
    if !output.status.success() {
        eprint!("{}{logs}", String::from_utf8_lossy(&output.stderr));
        cluster.print_logs();
        bail!("the Slurm array job failed ({})", output.status);
    }
    println!(
        "slurm: the array job ran in {:.1} s\n{logs}",
        t.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The array tasks' output files.
fn task_logs(dir: &Path) -> String {
    let mut logs: Vec<PathBuf> = fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    logs.retain(|p| p.extension().is_some_and(|e| e == "log"));
    logs.sort();
    logs.iter()
        .map(|p| {
            format!(
                "{}: {}",
                p.file_name()
                    .map(|n| n.to_string_lossy())
                    .unwrap_or_default(),
                fs::read_to_string(p).unwrap_or_default().trim_end()
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// A one-node Slurm cluster; its daemons stop when it is dropped.
struct Cluster {
    dir: PathBuf,
    conf: PathBuf,
    daemons: Vec<(&'static str, Child)>,
    keep: bool,
}

fn free_port() -> anyhow::Result<u16> {
    Ok(TcpListener::bind("127.0.0.1:0")?.local_addr()?.port())
}

fn text_of(program: &str, args: &[&str]) -> anyhow::Result<String> {
    let out = Command::new(program)
        .args(args)
        .env("PATH", "/usr/bin:/bin:/usr/sbin:/sbin")
        .output()
        .with_context(|| format!("cannot run {program}"))?;
    ensure!(out.status.success(), "{program} {} failed", args.join(" "));
    Ok(String::from_utf8_lossy(&out.stdout).trim().to_owned())
}

impl Cluster {
    fn start(keep: bool) -> anyhow::Result<Self> {
        let dir = std::env::temp_dir().join(format!("sead-slurm-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        for sub in ["munge", "state", "spool"] {
            fs::create_dir_all(dir.join(sub))?;
        }
        fs::set_permissions(dir.join("munge"), fs::Permissions::from_mode(0o755))?;
        let mut cluster = Self {
            conf: dir.join("slurm.conf"),
            dir,
            daemons: Vec::new(),
            keep,
        };
        cluster.start_munge()?;
        cluster.write_conf()?;
        let conf = cluster.conf.display().to_string();
        cluster.spawn("slurmctld", &["-D", "-i", "-f", &conf])?;
        cluster.spawn("slurmd", &["-D", "-f", &conf])?;
        cluster.wait_idle()?;
        Ok(cluster)
    }

    fn spawn(&mut self, daemon: &'static str, args: &[&str]) -> anyhow::Result<()> {
        let log = fs::File::create(self.dir.join(format!("{daemon}.out")))?;
        let child = Command::new(daemon)
            .args(args)
            .env("PATH", "/usr/bin:/bin:/usr/sbin:/sbin")
            .env("SLURM_CONF", &self.conf)
            .stdin(Stdio::null())
            .stdout(log.try_clone()?)
            .stderr(log)
            .spawn()
            .with_context(|| format!("cannot start {daemon}"))?;
        println!("slurm: started {daemon} (pid {})", child.id());
        self.daemons.push((daemon, child));
        Ok(())
    }

    fn socket(&self) -> PathBuf {
        self.dir.join("munge/munge.sock")
    }

    /// munged in the foreground with a fresh 1024-byte key, checked with munge | unmunge.
    fn start_munge(&mut self) -> anyhow::Result<()> {
        let key_path = self.dir.join("munge/munge.key");
        let mut key = vec![0u8; 1024];
        fs::File::open("/dev/urandom")?.read_exact(&mut key)?;
        fs::write(&key_path, &key)?;
        fs::set_permissions(&key_path, fs::Permissions::from_mode(0o400))?;
        let m = |name: &str| self.dir.join("munge").join(name).display().to_string();
        let args = [
            "-F".to_owned(),
            "-f".to_owned(),
            format!("--socket={}", self.socket().display()),
            format!("--key-file={}", key_path.display()),
            format!("--log-file={}", m("munged.log")),
            format!("--pid-file={}", m("munged.pid")),
            format!("--seed-file={}", m("munged.seed")),
        ];
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        self.spawn("munged", &args)?;
        let socket = self.socket().display().to_string();
        let deadline = Instant::now() + Duration::from_secs(10);
        loop {
            let credential = Command::new("munge").args(["-S", &socket, "-n"]).output()?;
            if credential.status.success() {
                let mut check = Command::new("unmunge")
                    .args(["-S", &socket])
                    .stdin(Stdio::piped())
                    .stdout(Stdio::null())
                    .spawn()?;
                if let Some(stdin) = check.stdin.as_mut() {
                    std::io::Write::write_all(stdin, &credential.stdout)?;
                }
                drop(check.stdin.take());
                ensure!(check.wait()?.success(), "munge credentials do not decode");
                return Ok(());
            }
            if Instant::now() > deadline {
                self.print_logs();
                bail!("munged did not start (see its log above)");
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// A minimal slurm.conf: this host as controller and only node (its hardware as
    /// `slurmd -C` reports it), free ports, files in the cluster directory.
    fn write_conf(&self) -> anyhow::Result<()> {
        let host = text_of("hostname", &["-s"])?;
        let node = text_of("slurmd", &["-C"])?;
        let node = node
            .lines()
            .find(|l| l.starts_with("NodeName="))
            .context("slurmd -C printed no NodeName line")?;
        let user = text_of("id", &["-un"])?;
        let d = |name: &str| self.dir.join(name).display().to_string();
        let conf = format!(
            "ClusterName=sead\n\
             SlurmctldHost={host}(127.0.0.1)\n\
             SlurmctldPort={ctld}\n\
             SlurmdPort={slurmd}\n\
             SlurmUser={user}\n\
             SlurmdUser={user}\n\
             AuthType=auth/munge\n\
             CredType=cred/munge\n\
             AuthInfo=socket={socket}\n\
             MpiDefault=none\n\
             ProctrackType=proctrack/linuxproc\n\
             TaskPlugin=task/none\n\
             SelectType=select/cons_tres\n\
             SelectTypeParameters=CR_CPU\n\
             SchedulerType=sched/backfill\n\
             ReturnToService=2\n\
             StateSaveLocation={state}\n\
             SlurmdSpoolDir={spool}\n\
             SlurmctldPidFile={ctld_pid}\n\
             SlurmdPidFile={slurmd_pid}\n\
             SlurmctldLogFile={ctld_log}\n\
             SlurmdLogFile={slurmd_log}\n\
             JobCompType=jobcomp/none\n\
             AccountingStorageType=accounting_storage/none\n\
             JobAcctGatherType=jobacct_gather/none\n\
             {node} NodeAddr=127.0.0.1 State=UNKNOWN\n\
             PartitionName=main Nodes={host} Default=YES MaxTime=INFINITE State=UP\n",
            ctld = free_port()?,
            slurmd = free_port()?,
            socket = self.socket().display(),
            state = d("state"),
            spool = d("spool"),
            ctld_pid = d("slurmctld.pid"),
            slurmd_pid = d("slurmd.pid"),
            ctld_log = d("slurmctld.log"),
            slurmd_log = d("slurmd.log"),
        );
        fs::write(&self.conf, conf)?;
        Ok(())
    }

    /// Waits until the node is idle (30 s at most).
    fn wait_idle(&mut self) -> anyhow::Result<()> {
        let deadline = Instant::now() + Duration::from_secs(30);
        loop {
            for (name, child) in &mut self.daemons {
                if let Some(status) = child.try_wait()? {
                    let name = *name;
                    self.print_logs();
                    bail!("{name} exited at start ({status}); see its log above");
                }
            }
            let state = Command::new("sinfo")
                .args(["-h", "-o", "%T"])
                .env("SLURM_CONF", &self.conf)
                .output()?;
            let state = String::from_utf8_lossy(&state.stdout).trim().to_owned();
            if state == "idle" {
                println!("slurm: one-node cluster up in {}", self.dir.display());
                return Ok(());
            }
            if Instant::now() > deadline {
                self.print_logs();
                bail!(
                    "the Slurm node is not idle after 30 s (state {state:?}); see the logs above"
                );
            }
            std::thread::sleep(Duration::from_millis(250));
        }
    }

    fn print_logs(&self) {
        for name in [
            "munge/munged.log",
            "munged.out",
            "slurmctld.log",
            "slurmctld.out",
            "slurmd.log",
            "slurmd.out",
        ] {
            if let Ok(text) = fs::read_to_string(self.dir.join(name)) {
                let tail: Vec<&str> = text.lines().rev().take(20).collect();
                eprintln!("--- {name} (last lines)");
                for line in tail.iter().rev() {
                    eprintln!("{line}");
                }
            }
        }
    }
}

impl Drop for Cluster {
    /// Stops the daemons started here, newest first: SIGTERM, then SIGKILL after 10 s.
    fn drop(&mut self) {
        for (name, child) in self.daemons.iter_mut().rev() {
            let _ = Command::new("kill")
                .args(["-TERM", &child.id().to_string()])
                .status();
            let deadline = Instant::now() + Duration::from_secs(10);
            while matches!(child.try_wait(), Ok(None)) && Instant::now() < deadline {
                std::thread::sleep(Duration::from_millis(50));
            }
            if matches!(child.try_wait(), Ok(None)) {
                let _ = child.kill();
            }
            let _ = child.wait();
            println!("slurm: stopped {name}");
        }
        if !self.keep {
            let _ = fs::remove_dir_all(&self.dir);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The study's arguments, from `sead batch` to the first option that only says how to
    /// run (threads, shard, output).
    fn study_arguments(block: &str) -> String {
        let joined = block.replace("\\\n", " ");
        let line = joined
            .lines()
            .map(str::trim)
            .find_map(|l| l.split_once("sead batch").map(|(_, rest)| rest))
            .unwrap_or_default();
        line.split(" --threads")
            .next()
            .unwrap_or_default()
            .split(" --out")
            .next()
            .unwrap_or_default()
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    }

    #[test]
    fn every_way_in_the_docs_runs_the_same_study() {
        let blocks = doc_blocks().unwrap();
        let plain = study_arguments(&blocks["sead-plain"]);
        assert!(plain.contains("--seeds"), "{plain}");
        for name in ["sead-parallel", "sead-slurm", "sead-k8s"] {
            assert_eq!(study_arguments(&blocks[name]), plain, "{name}");
        }
        let slurm = &blocks["sead-slurm"];
        assert!(slurm.starts_with("#!/bin/bash\n") && slurm.contains("#SBATCH --array=0-2"));
        assert!(
            blocks["sead-parallel"].contains("--shard {}/3")
                && blocks["sead-parallel"].contains("::: 0 1 2")
        );
    }
}
