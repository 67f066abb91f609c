# The merge of an ftarm study's shards: `ftarm merge` of every partial file on the shared
# volume into /parts/result.json (and the text report into /parts/result.txt). Kubernetes has
# no afterok dependency: apply it once the shards' Job is complete,
#   kubectl wait --for=condition=complete job/ftarm-shards --timeout=24h && kubectl apply -f merge-job.yaml
# ftarm merge refuses (exit 2, naming the shard) a missing, duplicate, truncated or foreign part.
# Not run on a cluster: validated offline against the schemas only (scale/k8s/validate.sh).
apiVersion: batch/v1
kind: Job
metadata:
  name: ftarm-merge
  labels:
    app.kubernetes.io/name: ftarm
spec:
  backoffLimit: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ftarm
        app.kubernetes.io/component: merge
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: ftarm:0.1.0
          command: ["/bin/sh", "-c"]
          args:
            - >-
              ftarm merge --json /parts/shard-*.json >/parts/result.json.tmp &&
              mv /parts/result.json.tmp /parts/result.json &&
              ftarm merge /parts/shard-*.json >/parts/result.txt
          resources:
            requests:
              cpu: "1"
              memory: 512Mi
          volumeMounts:
            - name: parts
              mountPath: /parts
      volumes:
        - name: parts
          persistentVolumeClaim:
            claimName: ftarm-parts
