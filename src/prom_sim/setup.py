from prom_common.entry_scripts import node_entry_scripts
from setuptools import find_packages, setup

package_name = 'prom_sim'
node_entry_scripts('node')   # lib/prom_sim/node starts in prom_common.entry (a stop in start-up: exit 0)

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    extras_require={'test': ['pytest']},
    zip_safe=True,
    maintainer='PROM-Net stack maintainers',
    maintainer_email='maintainers@prom-net.dev',
    description="MuJoCo recreation of the PROM-Net paper's virtual setup, datasets and benchmark.",
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'node = prom_sim.node:main',
            'generate = prom_sim.generate:main',
            'psnr_plot = prom_sim.psnr_plot:main',
        ],
    },
)
