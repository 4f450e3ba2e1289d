#!/usr/bin/env python3
"""Shape of the deploy recipes that cannot run here (no cluster, no registry),
issue 22 item 4. Contract:
  deploy/k8s/dataset-job.yaml     parses as YAML; a batch/v1 Job with
                                  completionMode Indexed; its container passes
                                  --shard "${JOB_COMPLETION_INDEX}/${SHARDS}" with
                                  SHARDS equal to completions, JOB_COMPLETION_INDEX
                                  from the pod's completion-index annotation; --out
                                  lies on a mounted volume backed by a claim.
  deploy/container/Containerfile  starts FROM debian:12 and apt-installs every
                                  package of scripts/install-deps.sh's demo group.
  deploy/slurm/dataset.sbatch     shards by SLURM_ARRAY_TASK_ID.
Exit 77 (skip) without PyYAML, unless PALPEBRA_REQUIRE_PYYAML=1 (scripts/test.sh).
Usage: deploy_shape_test.py SOURCE_DIR"""
import os
import re
import shlex
import sys

src = sys.argv[1]
try:
    import yaml
except ImportError:
    why = "PyYAML is not installed (Debian package python3-yaml, scripts/install-deps.sh test)"
    if os.environ.get("PALPEBRA_REQUIRE_PYYAML") == "1":
        print("FAIL: " + why)
        sys.exit(1)
    print("SKIP: " + why)
    sys.exit(77)

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


with open(os.path.join(src, "deploy/k8s/dataset-job.yaml")) as f:
    docs = [d for d in yaml.safe_load_all(f) if d is not None]
check(len(docs) == 1, "the manifest is one YAML document")
job = docs[0]
check(job.get("apiVersion") == "batch/v1" and job.get("kind") == "Job", "a batch/v1 Job")
spec = job.get("spec", {})
check(spec.get("completionMode") == "Indexed", "completionMode: Indexed")
completions = spec.get("completions")
check(isinstance(completions, int) and completions >= 1, "completions is a positive integer")
pod = spec.get("template", {}).get("spec", {})
check(pod.get("restartPolicy") in ("Never", "OnFailure"), "restartPolicy Never or OnFailure")
containers = pod.get("containers", [])
check(len(containers) == 1, "one container")
c = containers[0] if containers else {}
cmdline = " ".join(c.get("command", []) + c.get("args", []))
check("palpebra dataset" in cmdline, "the container runs palpebra dataset")
check('--shard "${JOB_COMPLETION_INDEX}/${SHARDS}"' in cmdline, "--shard from JOB_COMPLETION_INDEX and SHARDS")
env = {e["name"]: e for e in c.get("env", [])}
index_ref = env.get("JOB_COMPLETION_INDEX", {}).get("valueFrom", {}).get("fieldRef", {}).get("fieldPath", "")
check("batch.kubernetes.io/job-completion-index" in index_ref, "JOB_COMPLETION_INDEX from the completion-index annotation")
check(env.get("SHARDS", {}).get("value") == str(completions), "SHARDS equals completions")
out = re.search(r"--out\s+(\S+)", cmdline)
mounts = {m["name"]: m["mountPath"] for m in c.get("volumeMounts", [])}
on_mount = [n for n, p in mounts.items() if out and out.group(1).startswith(p.rstrip("/") + "/")]
check(len(on_mount) == 1, "--out lies on a mounted volume")
volumes = {v["name"]: v for v in pod.get("volumes", [])}
check(bool(on_mount) and "persistentVolumeClaim" in volumes.get(on_mount[0], {}), "that volume is a persistent volume claim")

with open(os.path.join(src, "deploy/container/Containerfile")) as f:
    lines = [l.strip() for l in f if l.strip() and not l.strip().startswith("#")]
check(bool(lines) and lines[0] == "FROM debian:12", "the Containerfile starts FROM debian:12")
text = open(os.path.join(src, "deploy/container/Containerfile")).read().replace("\\\n", " ")
installed = set()
for m in re.finditer(r"apt-get install([^&\n]*)", text):
    installed.update(t for t in shlex.split(m.group(1)) if not t.startswith("-"))
deps = open(os.path.join(src, "scripts/install-deps.sh")).read()
block = re.search(r"demo_packages=\((.*?)\n\)", deps, re.S).group(1)
demo = set()
for line in block.splitlines():
    demo.update(line.split("#")[0].split())
missing = sorted(demo - installed)
check(len(demo) > 10 and not missing, "the Containerfile installs the demo group's packages" + (f" (missing {missing})" if missing else ""))

sbatch = open(os.path.join(src, "deploy/slurm/dataset.sbatch")).read()
check("#SBATCH" in sbatch and "SLURM_ARRAY_TASK_ID" in sbatch and "--shard" in sbatch, "the sbatch script shards by SLURM_ARRAY_TASK_ID")

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
