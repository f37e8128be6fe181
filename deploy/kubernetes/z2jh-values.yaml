# Zero to JupyterHub (Helm chart "jupyterhub", 4.x) values for the splinelab course.
#
#   kubectl apply -n splinelab -f deploy/kubernetes/exchange-pvc.yaml
#   helm upgrade --install splinelab jupyterhub/jupyterhub -n splinelab \
#        --version 4.3.5 -f deploy/kubernetes/z2jh-values.yaml
#
# docs/deploy.md explains every choice and the sizing for 1000 students. Replace the two
# values marked CHANGE-ME (image registry, authenticator) before installing.

hub:
  # the hub and its database; its CPU is the limit on logins per second, not students
  resources:
    requests: {cpu: 500m, memory: 1Gi}
    limits: {cpu: "2", memory: 2Gi}
  db:
    type: sqlite-pvc
    pvc:
      storage: 5Gi
  config:
    JupyterHub:
      # CHANGE-ME: the university's login, e.g. GenericOAuthenticator or LTI13Authenticator
      authenticator_class: nativeauthenticator.NativeAuthenticator
    Authenticator:
      # hubadmin approves sign-ups (NativeAuthenticator); it is not the instructor, so the
      # instructor cannot enter students' servers
      admin_users: [hubadmin]
      allow_all: true
    NativeAuthenticator:
      open_signup: false
  extraConfig:
    splinelab-roles: |
      # Every pod runs under its own uid, so the nbgrader exchange's Unix permissions keep
      # students apart on the shared volume, as on the local hub: a student's uid is
      # STUDENT_UID_BASE + the hub's user id (the roster of the grading Job, docs/deploy.md),
      # the instructor's the configured custom.splinelab.instructorUid (below the students',
      # the owner of the exchange's outbound/ and the uid of the grading Job's course and
      # publish containers); the instructor's pod gets the instructor configuration
      # (formgrader, create-assignment).
      from z2jh import get_config

      INSTRUCTOR = get_config("custom.splinelab.instructor")
      INSTRUCTOR_UID = int(get_config("custom.splinelab.instructorUid"))
      STUDENT_UID_BASE = 10000

      def splinelab_roles(spawner):
          if spawner.user.name == INSTRUCTOR:
              role, spawner.uid = "instructor", INSTRUCTOR_UID
          else:
              role, spawner.uid = "student", STUDENT_UID_BASE + spawner.user.id
          spawner.environment["JUPYTER_CONFIG_PATH"] = f"/etc/splinelab/{role}"

      c.KubeSpawner.pre_spawn_hook = splinelab_roles

proxy:
  chp:
    resources:
      requests: {cpu: 200m, memory: 256Mi}
      limits: {cpu: "1", memory: 1Gi}
  https:
    enabled: true
    hosts: [splinelab.example.org]  # CHANGE-ME
    letsencrypt:
      contactEmail: admin@example.org

singleuser:
  image:
    name: registry.example.org/splinelab-singleuser  # CHANGE-ME: built from deploy/Dockerfile
    tag: "0.1.0"
    pullPolicy: IfNotPresent
  cmd: jupyterhub-singleuser
  defaultUrl: /lab
  uid: 1000   # the default; the pre_spawn_hook above gives each user their own
  fsGid: 100
  # per-user limits: lesson 03 measured at 338 MB RSS (server 171 + kernel 167), docs/deploy.md
  memory:
    guarantee: 512M
    limit: 1G
  cpu:
    guarantee: 0.05
    limit: 1
  startTimeout: 300
  storage:
    type: dynamic
    capacity: 1Gi
    homeMountPath: /home/jovyan
    extraVolumes:
      - name: nbgrader-exchange
        persistentVolumeClaim:
          claimName: nbgrader-exchange
    extraVolumeMounts:
      - name: nbgrader-exchange
        mountPath: /srv/nbgrader/exchange
  initContainers:
    # the exchange's layout before any student can make it (splinelab_course/hub/exchange.py, docs/deploy.md):
    # root 1777 (nbgrader wants it writable; sticky: nobody renames another's entry), the
    # course folder root's 0755, inbound 3733, feedback 0711; outbound the instructor's
    # (custom.splinelab.instructorUid, INSTRUCTOR_UID here). Idempotent; root with only the
    # capabilities chown and chmod of another's file need.
    - name: exchange-permissions
      image: busybox:1.36
      command:
        - sh
        - -c
        - >-
          cd /srv/nbgrader/exchange && chown 0:0 . && chmod 0755 .
          && mkdir -p splinelab/outbound splinelab/inbound splinelab/feedback
          && chown 0:0 splinelab splinelab/inbound splinelab/feedback
          && chown "$INSTRUCTOR_UID:$INSTRUCTOR_UID" splinelab/outbound
          && chmod 0755 splinelab splinelab/outbound
          && chmod 3733 splinelab/inbound && chmod 0711 splinelab/feedback && chmod 1777 .
      env:
        - name: INSTRUCTOR_UID
          value: "9000"          # = custom.splinelab.instructorUid
      securityContext:
        runAsUser: 0
        allowPrivilegeEscalation: false
        readOnlyRootFilesystem: true
        capabilities:
          drop: [ALL]
          add: [CHOWN, FOWNER]
      volumeMounts:
        - name: nbgrader-exchange
          mountPath: /srv/nbgrader/exchange
  networkPolicy:
    enabled: true
    egressAllowRules:
      privateIPs: false
      nonPrivateIPs: false  # lessons and grading need no network

# stop servers idle for an hour (every 10 minutes), and any server after 12 hours
cull:
  enabled: true
  users: false
  timeout: 3600
  every: 600
  concurrency: 10
  maxAge: 43200

scheduling:
  # pull the image on every node before a lecture, not when 200 students log in at once
  podPriority:
    enabled: true
  userPlaceholder:
    enabled: true
    replicas: 20
  userScheduler:
    enabled: true

prePuller:
  continuous:
    enabled: true
  hook:
    enabled: true

# the course's own settings (read by the hub's extraConfig with z2jh.get_config)
custom:
  splinelab:
    instructor: instructor     # CHANGE-ME: the instructor's hub user name
    instructorUid: 9000        # the instructor's Unix uid in every pod and in the grading Job
