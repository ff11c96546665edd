package macs.ofai.learning.esgm;

import java.nio.file.Path;

import org.omg.CORBA.ORB;

import macs.ofai.esgm.StreamInfo;
import macs.ofai.learning.modules.management.DeploymentTls;
import macs.ofai.learning.modules.management.TlsSettings;

/**
 * An ESGM client for the TLS tests, as a JVM of its own: {@code EsgmProbe (none|<host folder>) <url>}
 * lists the ESGM's streams through the bridge's client ORB (with that host's TLS installed, or
 * none) and prints {@code streams: OK <n>} or {@code streams: REFUSED <reason>}.
 */
public final class EsgmProbe {
    private EsgmProbe() {
    }

    public static void main(String[] args) throws Exception {
        if (!args[0].equals("none")) {
            DeploymentTls.install(DeploymentTls.load(TlsSettings.fromFolder(Path.of(args[0]))));
        }
        ORB orb = EsgmOrbs.newClientOrb(5000, 5000);
        try {
            StreamInfo[] streams = EsgmConnection.atUrl(orb, args[1]).listStreams();
            System.out.println("streams: OK " + streams.length);
        } catch (EsgmUnavailableException e) {
            System.out.println("streams: REFUSED " + e.getMessage().replace('\n', ' '));
        } finally {
            orb.shutdown(false);
        }
        System.out.flush();
        System.exit(0);
    }
}
