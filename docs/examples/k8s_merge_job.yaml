# Merges the shards of k8s_indexed_job.yaml once that Job is complete, then writes the report
# (and checks thresholds when THRESHOLDS names a file in the image). docs/scale-out.md.
#
#   kubectl wait --for=condition=complete --timeout=24h job/orchard-suite
#   kubectl apply -f docs/examples/k8s_merge_job.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: orchard-merge
spec:
  backoffLimit: 0       # merge refuses bad shards with a clear error; retrying cannot help
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.org/orchard-bench:latest
          env:
            - {name: RESULTS, value: /results/default}
            - {name: THRESHOLDS, value: ""}
          command: ["/bin/sh", "-c"]
          args:
            - |
              set -eu
              orchard-bench merge "$RESULTS"/shard-* --out "$RESULTS/merged"
              orchard-bench report "$RESULTS/merged"
              if [ -n "$THRESHOLDS" ]; then orchard-bench check "$RESULTS/merged" "$THRESHOLDS"; fi
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: orchard-results}
