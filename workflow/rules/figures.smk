# Stage "figures": one papermill-executed notebook per figure of the paper.


rule paper_figures:
    input:
        PAPER_FIGURE_TARGETS,
