package macs.ofai.learning.modules.it;

import java.io.IOException;
import java.io.InputStream;
import java.net.Socket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.GeneralSecurityException;
import java.security.KeyStore;
import java.security.Principal;
import java.security.PrivateKey;
import java.security.cert.X509Certificate;

import javax.net.ssl.KeyManager;
import javax.net.ssl.KeyManagerFactory;
import javax.net.ssl.SSLContext;
import javax.net.ssl.TrustManagerFactory;
import javax.net.ssl.X509KeyManager;

import macs.ofai.learning.modules.management.DeploymentCertificates;

/**
 * TLS as an outsider would speak it, with the JDK's plain JSSE: any key store (or none) and any
 * trust store of host folders made by DeploymentCertificates, and a key manager that presents its
 * certificate whatever CAs the server asks for (the JDK's own offers only keys of the CAs a server
 * names, so a certificate of another CA would never reach the server's check).
 */
public final class HostileTls {
    private HostileTls() {
    }

    /**
     * A client context with the key of host folder {@code keyHost} (null: no certificate) and the
     * trust store of host folder {@code trustHost}.
     */
    public static SSLContext context(Path keyHost, Path trustHost) throws IOException, GeneralSecurityException {
        KeyManager[] keys = null;
        if (keyHost != null) {
            char[] pass = password(keyHost);
            KeyStore ks = KeyStore.getInstance("PKCS12");
            try (InputStream in = Files.newInputStream(keyHost.resolve(DeploymentCertificates.KEY_STORE))) {
                ks.load(in, pass);
            }
            KeyManagerFactory kmf = KeyManagerFactory.getInstance("PKIX");
            kmf.init(ks, pass);
            keys = new KeyManager[] {new AlwaysPresent((X509KeyManager) kmf.getKeyManagers()[0])};
        }
        KeyStore ts = KeyStore.getInstance("PKCS12");
        try (InputStream in = Files.newInputStream(trustHost.resolve(DeploymentCertificates.TRUST_STORE))) {
            ts.load(in, password(trustHost));
        }
        TrustManagerFactory tmf = TrustManagerFactory.getInstance("PKIX");
        tmf.init(ts);
        SSLContext c = SSLContext.getInstance("TLS");
        c.init(keys, tmf.getTrustManagers(), null);
        return c;
    }

    private static char[] password(Path host) throws IOException {
        return Files.readAllLines(host.resolve(DeploymentCertificates.PASSWORD)).get(0).toCharArray();
    }

    /** Offers its one key to any server. */
    private record AlwaysPresent(X509KeyManager keys) implements X509KeyManager {
        @Override
        public String chooseClientAlias(String[] keyType, Principal[] issuers, Socket socket) {
            String[] aliases = keys.getClientAliases("EC", null);
            return aliases == null ? null : aliases[0];
        }

        @Override
        public String[] getClientAliases(String keyType, Principal[] issuers) {
            return keys.getClientAliases(keyType, null);
        }

        @Override
        public String[] getServerAliases(String keyType, Principal[] issuers) {
            return keys.getServerAliases(keyType, issuers);
        }

        @Override
        public String chooseServerAlias(String keyType, Principal[] issuers, Socket socket) {
            return keys.chooseServerAlias(keyType, issuers, socket);
        }

        @Override
        public X509Certificate[] getCertificateChain(String alias) {
            return keys.getCertificateChain(alias);
        }

        @Override
        public PrivateKey getPrivateKey(String alias) {
            return keys.getPrivateKey(alias);
        }
    }
}
