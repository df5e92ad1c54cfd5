"""Install the ROS-free core (src/osmag_copilot) for catkin_python_setup."""
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(
    packages=["osmag_copilot"],
    package_dir={"": "src"},
    package_data={"osmag_copilot": ["py.typed"]},
))
