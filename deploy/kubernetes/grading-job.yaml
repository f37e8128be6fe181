# Autograde every collected submission of the course in 20 shards: a Kubernetes Indexed Job.
# Pod k (JOB_COMPLETION_INDEX) copies the students with crc32(name) mod 20 == k from the
# course's submitted/ into its own scratch course (splinelab-course shard), grades that copy
# (splinelab-course autograde) and leaves the result in the course's shards/shard-k/. Then, in
# the instructor's terminal (docs/deploy.md):
#     splinelab-course merge --course ~/splinelab ~/splinelab/shards/*
#     nbgrader generate_feedback --all && nbgrader release_feedback --all
#
#   kubectl apply -n splinelab -f deploy/kubernetes/grading-job.yaml        (after nbgrader collect)
#   kubectl wait -n splinelab --for=condition=complete job/splinelab-autograde --timeout=2h
apiVersion: batch/v1
kind: Job
metadata:
  name: splinelab-autograde
  labels:
    app.kubernetes.io/part-of: splinelab
spec:
  completionMode: Indexed
  completions: 20              # shards; each pod grades about 1/20 of the submissions
  parallelism: 20
  backoffLimitPerIndex: 2      # a failed shard is retried on its own (Kubernetes >= 1.29)
  maxFailedIndexes: 0
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels:
        app.kubernetes.io/part-of: splinelab
        app.kubernetes.io/component: autograde
    spec:
      restartPolicy: Never
      automountServiceAccountToken: false   # student code never sees cluster credentials
      enableServiceLinks: false
      containers:
        - name: autograde
          image: registry.example.org/splinelab-singleuser:0.1.0   # CHANGE-ME: deploy/kubernetes/Dockerfile
          workingDir: /scratch
          env:
            - name: SHARDS
              value: "20"              # = completions
            - name: MPLBACKEND
              value: Agg
          command: ["sh", "-c"]
          args:
            - |
              set -eu
              k="${JOB_COMPLETION_INDEX}"
              python -P -m splinelab_course shard --course /opt/splinelab/exercises \
                  --index "$k" --count "$SHARDS" --into /scratch/shard
              python -P -m splinelab_course autograde --course /scratch/shard \
                  --hide /opt/splinelab/exercises
              out=/opt/splinelab/exercises/shards/shard-$k
              rm -rf "$out.tmp" && mkdir -p "$(dirname "$out")"
              cp -r /scratch/shard "$out.tmp" && rm -rf "$out" && mv "$out.tmp" "$out"
          # the grader isolates each submission (its own unprivileged user, mount, network
          # and PID namespaces, rlimits) when it runs as root with these capabilities; the
          # course is mounted at /opt/splinelab/exercises, which the sandbox always hides
          securityContext:
            runAsUser: 0
            allowPrivilegeEscalation: true
            capabilities:
              drop: [ALL]
              add: [SYS_ADMIN, SETUID, SETGID, CHOWN, DAC_OVERRIDE, FOWNER, KILL]
            appArmorProfile:
              type: Unconfined           # the default profile forbids the sandbox's mounts
          resources:
            requests:
              cpu: "1"
              memory: 2Gi
            limits:
              cpu: "1"
              memory: 4Gi                # the sandbox's own address-space limit is 3 GiB
          volumeMounts:
            - name: course
              mountPath: /opt/splinelab/exercises
              subPath: splinelab           # ~/splinelab in the instructor's home
            - name: scratch
              mountPath: /scratch
      volumes:
        - name: course
          persistentVolumeClaim:
            # CHANGE-ME: the instructor's home (Zero to JupyterHub names it claim-<user>), on a
            # ReadWriteMany storage class so that every shard's pod can mount it at once
            claimName: claim-instructor
        - name: scratch
          emptyDir:
            sizeLimit: 2Gi
