# A sharded linksyn run as a Kubernetes Indexed Job: pod K runs shard K of N
# (the index from JOB_COMPLETION_INDEX, read by --shard auto/N).
#
# Needs a ReadWriteMany PersistentVolumeClaim "linksyn-shared" holding
#   bin/linksyn      the linksyn binary (built for Linux x86-64 with glibc, e.g. on Debian 12)
#   problem.toml     the problem file
# Results go to /shared/run/shard-K-of-N/ on that volume; then apply linksyn-merge-job.yaml.
# To change N, change both completions and the N in --shard auto/N.
apiVersion: batch/v1
kind: Job
metadata:
  name: linksyn-shards
  labels:
    app.kubernetes.io/name: linksyn
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 3
  maxFailedIndexes: 0
  podFailurePolicy:
    rules:
      # A refused problem (exit 2) will fail again: do not retry it.
      - action: FailJob
        onExitCodes:
          containerName: linksyn
          operator: In
          values: [2]
      # Pre-emption or node drain: retry without counting it (the shard resumes).
      - action: Ignore
        onPodConditions:
          - type: DisruptionTarget
  template:
    metadata:
      labels:
        app.kubernetes.io/name: linksyn
    spec:
      restartPolicy: Never
      # linksyn stops cleanly on SIGTERM within the running alternatives.
      terminationGracePeriodSeconds: 120
      containers:
        - name: linksyn
          image: debian:bookworm-slim
          command: ["/shared/bin/linksyn"]
          args:
            - synth
            - /shared/problem.toml
            - --out
            - /shared/run
            - --shard
            - auto/8
            - --resume
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              memory: 2Gi
          volumeMounts:
            - name: shared
              mountPath: /shared
      volumes:
        - name: shared
          persistentVolumeClaim:
            claimName: linksyn-shared
