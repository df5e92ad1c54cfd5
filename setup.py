"""Install the ROS-free core (src/osmag_copilot) and its sub-packages for catkin_python_setup."""
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import find_packages, setup

setup(**generate_distutils_setup(
    packages=find_packages("src"),
    package_dir={"": "src"},
    package_data={"osmag_copilot": ["py.typed"]},
))
