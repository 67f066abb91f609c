# The shards of an ftarm study as an Indexed Job: pod k of `completions` runs shard k
# ($JOB_COMPLETION_INDEX) of N and writes /parts/shard-k.json. N must equal `completions`
# (8 here); the study and its arguments are the container's args (Table IV at the docs'
# precision here). A failed index is retried up to backoffLimitPerIndex times on its own.
# Not run on a cluster: validated offline against the schemas only (scale/k8s/validate.sh).
apiVersion: batch/v1
kind: Job
metadata:
  name: ftarm-shards
  labels:
    app.kubernetes.io/name: ftarm
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 2
  maxFailedIndexes: 8
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ftarm
        app.kubernetes.io/component: shard
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          # An image with the ftarm binary on PATH (see scale/k8s/README.md).
          image: ftarm:0.1.0
          env:
            - name: SHARDS
              value: "8"
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec ftarm workspace --positions 3000 --orientations 8 --threads 2
              --shard "$JOB_COMPLETION_INDEX/$SHARDS"
              --partial "/parts/shard-$JOB_COMPLETION_INDEX.json"
          resources:
            requests:
              cpu: "2"
              memory: 512Mi
            limits:
              memory: 1Gi
          volumeMounts:
            - name: parts
              mountPath: /parts
      volumes:
        - name: parts
          persistentVolumeClaim:
            claimName: ftarm-parts
