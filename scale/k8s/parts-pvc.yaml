# The volume the shards write their partial files to and the merge reads them from: one
# ReadWriteMany claim (NFS, CephFS, EFS, Filestore, Azure Files, ...), mounted at /parts by
# every pod. Not run on a cluster: validated offline against the schemas only.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: ftarm-parts
  labels:
    app.kubernetes.io/name: ftarm
spec:
  accessModes:
    - ReadWriteMany
  resources:
    requests:
      storage: 1Gi
