# `palpebra dataset` as a Kubernetes Indexed Job: one shard per completion
# index, all writing into one shared volume (docs/dataset.md, "Running at scale").
#   kubectl apply -f deploy/k8s/dataset-job.yaml
# Each pod runs shard JOB_COMPLETION_INDEX of `completions` shards; a pod that
# fails is retried (backoffLimitPerIndex) and skips the samples already complete,
# so a retried index finishes its shard. Edit `completions` and
# `parallelism`, the dataset arguments, the image (deploy/container/Containerfile)
# and the claim (a ReadWriteMany volume, e.g. NFS or CephFS).
apiVersion: batch/v1
kind: Job
metadata:
  name: palpebra-dataset
  labels:
    app: palpebra-dataset
spec:
  completionMode: Indexed
  completions: 100
  parallelism: 100
  backoffLimitPerIndex: 3
  maxFailedIndexes: 10
  template:
    metadata:
      labels:
        app: palpebra-dataset
    spec:
      restartPolicy: Never
      containers:
        - name: dataset
          image: registry.example.org/palpebra:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec palpebra dataset --head default --count 1000000 --size 160x96
              --camera left-eye --seed 1 --out /data/eyes
              --shard "${JOB_COMPLETION_INDEX}/${SHARDS}"
          env:
            # JOB_COMPLETION_INDEX is also set by Kubernetes itself for Indexed
            # Jobs; it is spelled out here from the pod's annotation.
            - name: JOB_COMPLETION_INDEX
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
            - name: SHARDS
              value: "100"
            - name: LP_NUM_THREADS
              value: "1"
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              cpu: "1"
              memory: 2Gi
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: palpebra-dataset
