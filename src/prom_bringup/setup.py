from glob import glob

from prom_common.entry_scripts import node_entry_scripts
from setuptools import find_packages, setup

package_name = 'prom_bringup'
node_entry_scripts('stack')   # lib/prom_bringup/stack starts in prom_common.entry (a stop in start-up: exit 0)

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/launch', glob('launch/*.launch.py')),
        ('share/' + package_name + '/config', glob('config/*.yaml') + glob('config/*.xml')),
    ],
    install_requires=['setuptools'],
    extras_require={'test': ['pytest']},
    zip_safe=True,
    maintainer='PROM-Net stack maintainers',
    maintainer_email='maintainers@prom-net.dev',
    description='The PROM-Net stack: launch file, parameter files and the `stack` runner.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'stack = prom_bringup.runner:main',
        ],
    },
)
