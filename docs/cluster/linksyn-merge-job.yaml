# Merges the shards written by linksyn-shards-job.yaml into /shared/run/merged
# (results.json, report.html, drawings). Apply it once the shards have completed:
#   kubectl wait --for=condition=complete job/linksyn-shards --timeout=24h
#   kubectl apply -f linksyn-merge-job.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: linksyn-merge
  labels:
    app.kubernetes.io/name: linksyn
spec:
  backoffLimit: 2
  template:
    metadata:
      labels:
        app.kubernetes.io/name: linksyn
    spec:
      restartPolicy: Never
      containers:
        - name: linksyn
          image: debian:bookworm-slim
          command: ["/shared/bin/linksyn"]
          args: ["merge", "/shared/run", "--out", "/shared/run/merged", "--force"]
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
          volumeMounts:
            - name: shared
              mountPath: /shared
      volumes:
        - name: shared
          persistentVolumeClaim:
            claimName: linksyn-shared
