"""A literate, tested reproduction of EUCLID (Yuan et al., ICLR 2023): model-based unsupervised RL with a multi-choice dynamics model"""

__version__ = "0.1.0"
