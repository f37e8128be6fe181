# The nbgrader exchange shared by every pod of the course (mounted at /srv/nbgrader/exchange
# by deploy/kubernetes/z2jh-values.yaml): ReadWriteMany, e.g. an NFS or CephFS storage class. Released
# assignments, submissions and feedback of 1000 students fit in 20 Gi (docs/deploy.md).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: nbgrader-exchange
  labels:
    app.kubernetes.io/part-of: splinelab
spec:
  accessModes: [ReadWriteMany]
  storageClassName: nfs-client  # CHANGE-ME: the cluster's RWX storage class
  resources:
    requests:
      storage: 20Gi
