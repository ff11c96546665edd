/** Integration tests of kurt2-esgm that start the whole architecture with bin/architecture (failsafe). */
package macs.ofai.robot.esgm.it;
