from setuptools import find_packages, setup

package_name = 'prom_common'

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
    description="What the PROM-Net packages share: configuration, node runner, errors, camera, encodings, footage.",
    license='Apache-2.0',
)
