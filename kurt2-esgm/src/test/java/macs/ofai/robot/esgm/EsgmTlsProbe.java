package macs.ofai.robot.esgm;

import java.nio.file.Path;

import org.omg.CORBA.ORB;

import macs.ofai.learning.esgm.EsgmConnection;
import macs.ofai.learning.esgm.EsgmOrbs;
import macs.ofai.learning.modules.management.DeploymentTls;
import macs.ofai.learning.modules.management.TlsSettings;

/**
 * A reader of an ESGM, for {@link RobotEsgmTlsTest}'s separate JVMs: {@code member HOST_FOLDER URL}
 * with the deployment's TLS, {@code stranger URL} without any. Prints {@code streams: N} where it
 * could list the streams, {@code refused: <why>} where it could not.
 */
public final class EsgmTlsProbe {
    private EsgmTlsProbe() {
    }

    public static void main(String[] args) {
        String url;
        if (args[0].equals("member")) {
            try {
                DeploymentTls.install(DeploymentTls.load(TlsSettings.fromFolder(Path.of(args[1]))));
            } catch (Exception e) {
                System.out.println("setup failed: " + e);
                System.exit(1);
            }
            url = args[2];
        } else {
            url = args[1];
        }
        ORB orb = EsgmOrbs.newClientOrb(5000, 5000);
        try {
            System.out.println("streams: " + EsgmConnection.atUrl(orb, url).listStreams().length);
        } catch (Exception e) {
            System.out.println("refused: " + e);
        } finally {
            orb.shutdown(false);
        }
        System.out.flush();
        System.exit(0);
    }
}
