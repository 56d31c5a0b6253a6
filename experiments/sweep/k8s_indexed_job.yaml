# The paper-size planner sweep as a Kubernetes Indexed Job: one shard per
# completion index. The image holds a checkout with
# bazel-bin/experiments/planner_benchmark built (any Debian 12 image after
# tools/setup.sh and `bazel build //experiments:planner_benchmark`); results
# go to a shared volume.
#
#   kubectl apply -f experiments/sweep/k8s_indexed_job.yaml
#   # when the Job is complete, from any pod that mounts the volume:
#   planner_benchmark --merge /results/shard-*.jsonl --json=/results/all.json \
#       --csv=/results/all.csv --ompl_log=/results/all.log
#
# Keep completions and --shard_count equal. A pod that is restarted
# continues its own shard (--resume).
apiVersion: batch/v1
kind: Job
metadata:
  name: vamrmp-sweep
spec:
  completionMode: Indexed
  completions: 64
  parallelism: 16
  backoffLimitPerIndex: 3  # Kubernetes 1.29+; on older clusters use backoffLimit
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: vamrmp:latest  # your image with the built benchmark
          workingDir: /vamrmp
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec bazel-bin/experiments/planner_benchmark --paper
              --shard_index="${JOB_COMPLETION_INDEX}" --shard_count=64
              --output="/results/shard-${JOB_COMPLETION_INDEX}.jsonl" --resume
          resources:
            requests: {cpu: "1", memory: 2Gi}
            limits: {cpu: "1", memory: 2Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: vamrmp-results  # a ReadWriteMany claim of your cluster
