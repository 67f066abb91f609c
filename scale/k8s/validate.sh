#!/usr/bin/env bash
# Validates the manifests of scale/k8s offline against the Kubernetes schemas
# (kubernetes-validate from PyPI, strict: unknown fields are errors) and checks that the
# Indexed Job's shard count equals its completions. Installs kubernetes-validate into a venv
# under target/ (idempotent). The manifests have not run on a cluster.
set -euo pipefail
cd "$(dirname "$0")/../.."
VENV=${K8S_VALIDATE_VENV:-target/k8s-validate-venv}
K8S_VERSION=${K8S_VERSION:-1.31.0}
if [ ! -x "$VENV/bin/kubernetes-validate" ]; then
  python3 -m venv "$VENV" 2>/dev/null || {
    export DEBIAN_FRONTEND=noninteractive
    apt-get -o DPkg::Lock::Timeout=300 update >/dev/null
    apt-get -o DPkg::Lock::Timeout=300 install -y --no-install-recommends python3-venv >/dev/null
    rm -rf "$VENV"
    python3 -m venv "$VENV"
  }
  "$VENV/bin/pip" install --quiet --disable-pip-version-check 'kubernetes-validate>=1.31'
fi
"$VENV/bin/kubernetes-validate" --strict -k "$K8S_VERSION" scale/k8s/*.yaml
# The shard count the pods pass to --shard must be the Job's completions.
completions=$(sed -n 's/^  completions: *\([0-9]*\)$/\1/p' scale/k8s/shards-job.yaml)
shards=$(grep -A1 'name: SHARDS' scale/k8s/shards-job.yaml | sed -n 's/.*value: "\([0-9]*\)"/\1/p')
[ -n "$completions" ] && [ "$completions" = "$shards" ] || {
  echo "shards-job.yaml: SHARDS=$shards but completions=$completions" >&2
  exit 1
}
grep -q 'completionMode: Indexed' scale/k8s/shards-job.yaml
echo "scale/k8s: $(ls scale/k8s/*.yaml | wc -l) manifests valid for Kubernetes $K8S_VERSION (strict), $shards shards"
