import os
from glob import glob

from prom_common.entry_scripts import node_entry_scripts
from setuptools import find_packages, setup

package_name = 'prom_predictor'
node_entry_scripts('node')   # lib/prom_predictor/node starts in prom_common.entry (a stop in start-up: exit 0)

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        # The shipped models (src/prom_predictor/models links to the repository's models/), so that on a robot
        # `ros2 run prom_predictor node` finds its default model under share/prom_predictor/models/.
        *[(os.path.join('share', package_name, os.path.dirname(f)), [f])
          for f in sorted(glob('models/*/*')) if os.path.isfile(f)],
    ],
    install_requires=['setuptools'],
    extras_require={'test': ['pytest']},
    zip_safe=True,
    maintainer='PROM-Net stack maintainers',
    maintainer_email='maintainers@prom-net.dev',
    description="PROM-Net visual motion prediction: model, training, evaluation, export and node.",
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'node = prom_predictor.node:main',
            'train = prom_predictor.train:main',
            'evaluate = prom_predictor.evaluate:main',
            'export = prom_predictor.export:main',
            'predict = prom_predictor.predict:main',
        ],
    },
)
