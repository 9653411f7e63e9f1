# An orchard-bench suite as a Kubernetes Indexed Job (docs/scale-out.md): pod i runs shard i of N
# (JOB_COMPLETION_INDEX is set by the Job controller, Kubernetes >= 1.24), all pods write into
# one ReadWriteMany volume. When the Job is complete, k8s_merge_job.yaml merges the shards.
#
#   kubectl apply -f docs/examples/k8s_indexed_job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/orchard-suite
#   kubectl apply -f docs/examples/k8s_merge_job.yaml
#
# The image holds the orchard-bench binary and the scenarios/ folder (working dir). A pod that
# fails is replaced by one with the same index, which resumes that shard.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: orchard-results
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 20Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: orchard-suite
spec:
  completionMode: Indexed
  completions: 8        # N, the number of shards: keep equal to SHARDS below
  parallelism: 8        # pods at a time
  backoffLimit: 16
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: registry.example.org/orchard-bench:latest
          env:
            - {name: SUITE, value: default}
            - {name: SHARDS, value: "8"}
            - {name: RESULTS, value: /results/default}
            - {name: JOBS, value: "4"}
          command: ["/bin/sh", "-c"]
          args:
            - |
              set -eu
              out="$RESULTS/shard-$JOB_COMPLETION_INDEX"
              if [ -f "$out/suite.json" ]; then resume=--resume; else resume=; fi
              exec orchard-bench suite "$SUITE" --out "$out" --shard "$JOB_COMPLETION_INDEX/$SHARDS" --jobs "$JOBS" $resume
          resources:
            requests: {cpu: "4", memory: 8Gi}
            limits: {memory: 8Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: orchard-results}
