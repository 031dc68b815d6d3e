"""The paper's experiments: protocols, multi-seed runs, tables and figures.

    python -m experiments.run table1 --seeds 3 --steps 100000   # train, then report
    python -m experiments.report results/table1                 # report only

Dependencies run one way: experiments -> saacjax -> envs.
"""
