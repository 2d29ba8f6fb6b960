"""SB3 training and loading of learned policies for the stewart_gym environments."""
