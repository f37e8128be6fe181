# Collect, autograde and release the feedback of the course in 20 shards: a Kubernetes Indexed
# Job that does what `splinelab-course hub grade` does on one machine, with the same collector
# and each step in a container of its own with the least privilege it needs (docs/deploy.md,
# "Grading on Kubernetes"). Pod k (JOB_COMPLETION_INDEX):
#   1. course    (the instructor's uid, no capabilities): copies the instructor side of the
#                course (src/, source/, release/; links resolved as the instructor) from the
#                instructor's home, read-only, into the pod's scratch volume;
#   2. collect   (uid 0 with DAC_READ_SEARCH only, read-only root and exchange):
#                `splinelab-course hub collect`, the one-machine hub's collector: only regular
#                single-link files owned by the student the folder names (the roster's uid),
#                opened without following links; refusals in collect-report.txt;
#   3. autograde (uid 0 with the sandbox's capabilities; neither the exchange nor the
#                instructor's home is mounted): the image's own root-owned nbgrader_config.py,
#                never the instructor's; the shard of students with crc32(name) mod 20 == k;
#                `splinelab-course autograde` in the grader's sandbox, then the feedback pages;
#   4. release   (uid 0 with no capability but write access to the exchange):
#                `splinelab-course hub release-feedback`: the grader's pages, only if every
#                grading.json says "isolated": true;
#   5. publish   (the instructor's uid, no capabilities): the shard's results into the
#                instructor's course, shards/shard-k/.
# Then, in the instructor's terminal:  splinelab-course merge --course ~/splinelab ~/splinelab/shards/*
#
#   kubectl create configmap -n splinelab splinelab-roster --from-file=students.json  (docs/deploy.md)
#   kubectl apply -n splinelab -f deploy/kubernetes/grading-job.yaml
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
      securityContext:
        seccompProfile:
          type: RuntimeDefault
      initContainers:
        - name: course
          image: registry.example.org/splinelab-singleuser:0.1.0   # CHANGE-ME: deploy/kubernetes/Dockerfile
          command: ["sh", "-c"]
          args:
            - |
              set -eu
              mkdir -p /scratch/instructor
              cd /opt/splinelab/exercises
              for d in src source release; do
                  if [ -d "$d" ]; then cp -rL "$d" /scratch/instructor/; fi
              done
          securityContext:
            runAsUser: 9000              # = custom.splinelab.instructorUid of z2jh-values.yaml
            runAsGroup: 9000
            runAsNonRoot: true
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
          volumeMounts:
            - name: course
              mountPath: /opt/splinelab/exercises
              subPath: splinelab           # ~/splinelab in the instructor's home
              readOnly: true
            - name: scratch
              mountPath: /scratch
        - name: collect
          image: registry.example.org/splinelab-singleuser:0.1.0   # CHANGE-ME
          command: ["python", "-P", "-m", "splinelab_course", "hub", "collect",
                    "--exchange", "/srv/nbgrader/exchange",
                    "--roster", "/etc/splinelab/roster/students.json",
                    "--into", "/scratch/collected"]
          # root only to read what students wrote (inbound is 3733, their files theirs):
          # DAC_READ_SEARCH reads any file, nothing else of root's powers is kept
          securityContext:
            runAsUser: 0
            runAsNonRoot: false
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
              add: [DAC_READ_SEARCH]
          volumeMounts:
            - name: nbgrader-exchange
              mountPath: /srv/nbgrader/exchange
              readOnly: true
            - name: roster
              mountPath: /etc/splinelab/roster
              readOnly: true
            - name: scratch
              mountPath: /scratch
        - name: autograde
          image: registry.example.org/splinelab-singleuser:0.1.0   # CHANGE-ME
          workingDir: /scratch
          env:
            - name: SHARDS
              value: "20"              # = completions
            - name: MPLBACKEND
              value: Agg
            - name: JUPYTER_CONFIG_PATH  # none of the roles' configuration: the defaults only
              value: /opt/splinelab/grading/jupyter
          command: ["sh", "-c"]
          args:
            - |
              set -eu
              k="${JOB_COMPLETION_INDEX}"
              mkdir /scratch/course
              cp -r /scratch/instructor/. /scratch/collected/. /scratch/course/
              install -m 0644 /opt/splinelab/grading/nbgrader_config.py /scratch/course/
              python -P -m splinelab_course shard --course /scratch/course \
                  --index "$k" --count "$SHARDS" --into /scratch/shard
              python -P -m splinelab_course autograde --course /scratch/shard
              python -P -m splinelab_course feedback --course /scratch/shard
              cp /scratch/collected/collect-report.txt /scratch/shard/
              chmod -R a+rX /scratch/shard
          # the grader isolates each submission (its own unprivileged user, mount, network
          # and PID namespaces, rlimits): it must be root with these capabilities, an
          # unconfined AppArmor profile (the default one forbids its mounts) and a writable
          # root file system (useradd writes /etc/passwd), and a writable cgroup (its jails'
          # memory and pids limits: docs/deploy.md); it sees only the scratch volume
          securityContext:
            runAsUser: 0
            runAsNonRoot: false
            allowPrivilegeEscalation: true
            capabilities:
              drop: [ALL]
              add: [SYS_ADMIN, SETUID, SETGID, CHOWN, DAC_OVERRIDE, FOWNER, KILL]
            appArmorProfile:
              type: Unconfined
          resources:
            requests:
              cpu: "1"
              memory: 2Gi
            limits:
              cpu: "1"
              memory: 4Gi                # the sandbox's own cgroup limit is 3 GiB
          volumeMounts:
            - name: scratch
              mountPath: /scratch
        - name: release
          image: registry.example.org/splinelab-singleuser:0.1.0   # CHANGE-ME
          command: ["python", "-P", "-m", "splinelab_course", "hub", "release-feedback",
                    "--exchange", "/srv/nbgrader/exchange", "--course", "/scratch/shard"]
          # root only because the exchange's feedback folder is root's (0711); no capability
          securityContext:
            runAsUser: 0
            runAsNonRoot: false
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
          volumeMounts:
            - name: nbgrader-exchange
              mountPath: /srv/nbgrader/exchange
            - name: scratch
              mountPath: /scratch
              readOnly: true
      containers:
        - name: publish
          image: registry.example.org/splinelab-singleuser:0.1.0   # CHANGE-ME
          command: ["sh", "-c"]
          args:
            - |
              set -eu
              out=/opt/splinelab/exercises/shards/shard-${JOB_COMPLETION_INDEX}
              rm -rf "$out.tmp" && mkdir -p "$(dirname "$out")"
              cp -r /scratch/shard "$out.tmp" && rm -rf "$out" && mv "$out.tmp" "$out"
          securityContext:
            runAsUser: 9000              # = custom.splinelab.instructorUid of z2jh-values.yaml
            runAsGroup: 9000
            runAsNonRoot: true
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
          volumeMounts:
            - name: course
              mountPath: /opt/splinelab/exercises
              subPath: splinelab
            - name: scratch
              mountPath: /scratch
              readOnly: true
      volumes:
        - name: course
          persistentVolumeClaim:
            # CHANGE-ME: the instructor's home (Zero to JupyterHub names it claim-<user>), on a
            # ReadWriteMany storage class so that every shard's pod can mount it at once
            claimName: claim-instructor
        - name: nbgrader-exchange
          persistentVolumeClaim:
            claimName: nbgrader-exchange
        - name: roster
          configMap:
            name: splinelab-roster     # students.json: {"student": uid}, docs/deploy.md
        - name: scratch
          emptyDir:
            sizeLimit: 2Gi
